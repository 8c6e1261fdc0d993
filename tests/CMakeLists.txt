# One test binary per area: tests/<area>/*.cpp -> activa_<area>_tests.
# Each links everything, so a test may use any layer (a primitive against the simulator, say).
file(GLOB areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS areas)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} OR area STREQUAL "data")
    continue()
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  set(target activa_${area}_tests)
  add_executable(${target} ${srcs})
  target_link_libraries(${target} PRIVATE activa_all activa_warnings GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    ACTIVA_SOURCE_DIR="${ACTIVA_SOURCE_DIR}"
    ACTIVA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(area STREQUAL "manager")
    target_link_libraries(${target} PRIVATE PkgConfig::HTTPLIB)  # raw HTTP requests (Origin, bodies)
    target_compile_definitions(${target} PRIVATE ACTIVA_BINARY="$<TARGET_FILE:activa>")  # `activa push` end to end
    add_dependencies(${target} activa)
  endif()
  gtest_discover_tests(${target} WORKING_DIRECTORY ${ACTIVA_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endforeach()

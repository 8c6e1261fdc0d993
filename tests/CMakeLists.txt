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
  list(LENGTH srcs n)
  if(n GREATER 3)  # a precompiled header pays for itself from a few files on
    if(area STREQUAL "manager")
      activa_precompile(${target} eigen yaml json gtest httplib)
    else()
      activa_precompile(${target} eigen yaml json gtest)
    endif()
  endif()
  # Labelled by area, so a build that makes only some binaries (tools/test.sh's ThreadSanitizer
  # one) runs theirs with ctest -L, in parallel.
  gtest_discover_tests(${target} WORKING_DIRECTORY ${ACTIVA_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area})
endforeach()

# The schema as an editor sees it: ajv in strict mode over the schema and the test files
# (tests/schema/ajv_check.mjs; `npm ci` there, run by tools/install-deps.sh). Skipped, with the
# reason in the output, when node or the packages are missing.
add_test(NAME schema_ajv_strict
  COMMAND sh -c "command -v node >/dev/null 2>&1 || { echo 'SKIPPED: node is not installed'; exit 77; }; exec node tests/schema/ajv_check.mjs"
  WORKING_DIRECTORY ${ACTIVA_SOURCE_DIR})
set_tests_properties(schema_ajv_strict PROPERTIES SKIP_RETURN_CODE 77)

# The shipped behaviours' unit tests (behaviors/*.test.yaml), as `activa test` runs them.
add_test(NAME behavior_unit_tests COMMAND activa test behaviors WORKING_DIRECTORY ${ACTIVA_SOURCE_DIR})

# The schema `activa schema` writes (the engine's components, inputs and each file's states), as
# an editor sees it: ajv in strict mode accepts the shipped behaviours and flags unknown names.
add_test(NAME schema_engine_ajv_strict
  COMMAND sh -c "command -v node >/dev/null 2>&1 || { echo 'SKIPPED: node is not installed'; exit 77; }; $<TARGET_FILE:activa> schema --out ${CMAKE_BINARY_DIR}/behavior.engine.schema.json && exec node tests/schema/ajv_engine_check.mjs ${CMAKE_BINARY_DIR}/behavior.engine.schema.json"
  WORKING_DIRECTORY ${ACTIVA_SOURCE_DIR})
set_tests_properties(schema_engine_ajv_strict PROPERTIES SKIP_RETURN_CODE 77)

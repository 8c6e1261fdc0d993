file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(activa_bench ${srcs})
target_link_libraries(activa_bench PRIVATE activa_all activa_warnings benchmark::benchmark benchmark::benchmark_main
  PkgConfig::HTTPLIB)  # the Manager's streaming clients
target_compile_definitions(activa_bench PRIVATE ACTIVA_SOURCE_DIR="${ACTIVA_SOURCE_DIR}")
# build/activa_bench, next to build/activa
set_target_properties(activa_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

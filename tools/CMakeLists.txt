# The closed-loop runner is a library: `activa sim`, the acceptance tests and the benchmarks use it.
file(GLOB runner_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runner/*.cpp)
add_library(activa_runner STATIC ${runner_srcs})
target_include_directories(activa_runner PUBLIC ${ACTIVA_SOURCE_DIR})
target_link_libraries(activa_runner PUBLIC activa_language activa_platform activa_vision PRIVATE activa_warnings)
target_compile_definitions(activa_runner PRIVATE ACTIVA_SOURCE_DIR="${ACTIVA_SOURCE_DIR}")

file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(activa main.cpp command.cpp ${srcs})
target_link_libraries(activa PRIVATE activa_all activa_warnings CLI11::CLI11)
set_target_properties(activa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

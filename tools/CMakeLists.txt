file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(activa ${srcs})
target_link_libraries(activa PRIVATE activa_all activa_warnings CLI11::CLI11)
set_target_properties(activa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

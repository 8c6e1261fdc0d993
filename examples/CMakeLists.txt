# Custom components written the way a user would: one file each, registered in one line.
file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(activa_examples STATIC ${srcs})
target_include_directories(activa_examples PUBLIC ${ACTIVA_SOURCE_DIR})
target_link_libraries(activa_examples PUBLIC activa_core activa_platform PRIVATE activa_warnings)

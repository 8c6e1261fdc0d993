file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(activa_engine STATIC ${srcs})
target_include_directories(activa_engine PUBLIC ${ACTIVA_SOURCE_DIR})
target_link_libraries(activa_engine PUBLIC yaml-cpp PkgConfig::LUA nlohmann_json::nlohmann_json PRIVATE activa_warnings)

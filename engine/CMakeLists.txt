# Three libraries, each depending only on the ones before it:
#   activa_files    reading users' files: one Diagnostic, Result<T>, the YAML reading layer
#   activa_core     the runtime: components, ports, activation tree, scheduler, stats, introspection
#                   (no YAML, no Lua: a primitive links only this)
#   activa_language the behaviour language: YAML state machines, Lua sandbox, checker, hot reload
file(GLOB files_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/files/*.cpp)
add_library(activa_files STATIC ${files_srcs})
target_include_directories(activa_files PUBLIC ${ACTIVA_SOURCE_DIR})
target_link_libraries(activa_files PUBLIC yaml-cpp nlohmann_json::nlohmann_json PRIVATE activa_warnings)

file(GLOB core_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(activa_core STATIC ${core_srcs})
target_include_directories(activa_core PUBLIC ${ACTIVA_SOURCE_DIR})
target_link_libraries(activa_core PRIVATE activa_warnings)

file(GLOB_RECURSE language_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/language/*.cpp)
add_library(activa_language STATIC ${language_srcs})
target_link_libraries(activa_language PUBLIC activa_core activa_files PkgConfig::LUA PRIVATE activa_warnings)
target_compile_definitions(activa_language PRIVATE ACTIVA_SCHEMA_FILE="${ACTIVA_SOURCE_DIR}/schemas/behavior.schema.json")
activa_precompile(activa_language yaml json)

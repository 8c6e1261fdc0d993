# The Manager (paper section 6): the server in every engine host, and the client of push/status.
file(GLOB manager_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/manager/*.cpp)
add_library(activa_manager STATIC ${manager_srcs})
target_include_directories(activa_manager PUBLIC ${ACTIVA_SOURCE_DIR})
# FixMove's MotionLibrary, which the movement tool shares, comes from activa_primitives: every
# program links that whole (activa_all), so it is not named here (twice would be refused).
target_link_libraries(activa_manager PUBLIC activa_language activa_platform activa_vision
  PRIVATE PkgConfig::HTTPLIB activa_warnings)
# The web pages it serves, bundled from tools/manager/web (manager/web/CMakeLists.txt).
target_compile_definitions(activa_manager PRIVATE ACTIVA_MANAGER_WEB_DIR="${CMAKE_BINARY_DIR}/web")
activa_precompile(activa_manager eigen yaml json httplib)
add_subdirectory(manager/web)

# The closed-loop runner is a library: `activa sim`, the acceptance tests and the benchmarks use it.
file(GLOB runner_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runner/*.cpp)
add_library(activa_runner STATIC ${runner_srcs})
target_include_directories(activa_runner PUBLIC ${ACTIVA_SOURCE_DIR})
target_link_libraries(activa_runner PUBLIC activa_language activa_platform activa_vision activa_manager PRIVATE activa_warnings)
target_compile_definitions(activa_runner PRIVATE ACTIVA_SOURCE_DIR="${ACTIVA_SOURCE_DIR}")
activa_precompile(activa_runner eigen yaml json)

# The checker of every kind of user file: `activa check` and the checker tests use it.
file(GLOB check_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/check/*.cpp)
add_library(activa_check STATIC ${check_srcs})
target_include_directories(activa_check PUBLIC ${ACTIVA_SOURCE_DIR})
target_link_libraries(activa_check PUBLIC activa_language activa_platform activa_vision PRIVATE activa_warnings)

file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(activa main.cpp command.cpp ${srcs})
target_link_libraries(activa PRIVATE activa_all activa_warnings CLI11::CLI11)
activa_precompile(activa eigen yaml json cli)
set_target_properties(activa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# `activa sim` serves the pages: building it bundles them too (when npm ci has been run).
if(TARGET activa_manager_web)
  add_dependencies(activa activa_manager_web)
endif()

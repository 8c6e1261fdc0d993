# The Manager's web pages, bundled by esbuild into the build folder's web/, which the manager
# serves. Needs the npm packages of package-lock.json (npm ci here; tools/install-deps.sh does
# it); without them the pages are not built and the server says so at its root URL.
find_program(ACTIVA_NODE node)
set(web ${CMAKE_CURRENT_SOURCE_DIR})
if(ACTIVA_NODE AND EXISTS ${web}/node_modules/esbuild)
  file(GLOB_RECURSE web_srcs CONFIGURE_DEPENDS ${web}/src/*)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/web/app.js
    COMMAND ${ACTIVA_NODE} ${web}/build.mjs --outdir ${CMAKE_BINARY_DIR}/web
    DEPENDS ${web_srcs} ${web}/build.mjs ${web}/package-lock.json ${ACTIVA_SOURCE_DIR}/schemas/behavior.schema.json
    COMMENT "Bundling the Manager's web pages into ${CMAKE_BINARY_DIR}/web"
    VERBATIM)
  add_custom_target(activa_manager_web ALL DEPENDS ${CMAKE_BINARY_DIR}/web/app.js)
else()
  message(STATUS "The Manager's web pages are not built: run `npm ci` in tools/manager/web (tools/install-deps.sh)")
endif()

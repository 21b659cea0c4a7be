# web: the studio's page. `npm ci` (only when node_modules is missing or older than the
# lockfile) and esbuild bundle src/ into BUILD/share/sinew/web, where `sinew studio` finds it
# from BUILD/bin (support's Resource::web) and from where `cmake --install` copies it to
# PREFIX/share/sinew/web. After one `npm ci` the build needs no network. Without node or npm
# the page is not built (the studio then serves its API only) and its browser test is skipped.
find_program(SINEW_NODE NAMES node nodejs)
find_program(SINEW_NPM NAMES npm)
set(SINEW_WEB_DIR ${PROJECT_BINARY_DIR}/share/sinew/web)
if(NOT SINEW_NODE OR NOT SINEW_NPM)
  message(STATUS "studio: node or npm not found: the studio's page is not built and its browser "
                 "test is skipped (scripts/install-deps installs nodejs and npm)")
  set(SINEW_WEB_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(SINEW_WEB_BUILT ON PARENT_SCOPE)

set(_web ${CMAKE_CURRENT_SOURCE_DIR})
set(_stamp ${_web}/node_modules/.package-lock.json)  # written by npm ci
add_custom_command(
  OUTPUT ${_stamp}
  COMMAND ${SINEW_NPM} ci --no-audit --no-fund --loglevel=error
  DEPENDS ${_web}/package.json ${_web}/package-lock.json
  WORKING_DIRECTORY ${_web}
  COMMENT "studio: npm ci (web/node_modules, from package-lock.json)")
file(GLOB _sources CONFIGURE_DEPENDS ${_web}/src/*)
set(_outputs ${SINEW_WEB_DIR}/studio.js ${SINEW_WEB_DIR}/index.html ${SINEW_WEB_DIR}/studio.css)
add_custom_command(
  OUTPUT ${_outputs}
  COMMAND ${SINEW_NODE} ${_web}/build.mjs ${SINEW_WEB_DIR}
  DEPENDS ${_sources} ${_web}/build.mjs ${_stamp}
  WORKING_DIRECTORY ${_web}
  COMMENT "studio: esbuild web/src -> share/sinew/web")
add_custom_target(sinew_web ALL DEPENDS ${_outputs})
install(FILES ${_outputs} DESTINATION ${CMAKE_INSTALL_DATADIR}/sinew/web)

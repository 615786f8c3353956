# The page template of `arena report` (docs/report.md): `npm ci` installs the pinned libraries of
# package-lock.json into web/node_modules, `node build.mjs` assembles web/dist/report.html, which
# is staged in the build tree's share/arena/web beside libarena.so; src/io/report.cpp reads it there (or in the
# installed share/arena/web).
# Neither step fails the build: without node, npm or the npm registry the build goes on, warns, and
# `arena report` then fails with a message saying what is missing (no half-built page is left).
find_program(ARENA_NODE_EXECUTABLE NAMES node nodejs)
find_program(ARENA_NPM_EXECUTABLE npm)
set(ARENA_WEB_DIR ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB ARENA_WEB_SOURCES CONFIGURE_DEPENDS ${ARENA_WEB_DIR}/src/*)
if(ARENA_NODE_EXECUTABLE AND ARENA_NPM_EXECUTABLE)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_page.stamp
    COMMAND ${CMAKE_COMMAND} -DNODE=${ARENA_NODE_EXECUTABLE} -DNPM=${ARENA_NPM_EXECUTABLE} -DWEB_DIR=${ARENA_WEB_DIR}
            -DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/report_page.stamp
            -DSTAGE_DIR=${PROJECT_BINARY_DIR}/share/arena/web -P ${ARENA_WEB_DIR}/build_page.cmake
    DEPENDS ${ARENA_WEB_DIR}/package.json ${ARENA_WEB_DIR}/package-lock.json ${ARENA_WEB_DIR}/build.mjs
            ${ARENA_WEB_DIR}/build_page.cmake ${ARENA_WEB_SOURCES}
    COMMENT "web: npm ci (pinned three.js, esbuild, playwright-core) and the report page template"
    VERBATIM)
  add_custom_target(arena_web ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/report_page.stamp)
else()
  message(WARNING "arena: node or npm not found: `arena report` will not work until they are installed "
                  "(scripts/setup.sh) and the build is re-run")
endif()
install(DIRECTORY ${ARENA_WEB_DIR}/dist/ DESTINATION ${CMAKE_INSTALL_DATADIR}/arena/web OPTIONAL
        FILES_MATCHING PATTERN "report.html")

# Run by web/CMakeLists.txt: npm ci (skipped when node_modules is newer than the lock file), then
# node build.mjs, and the page staged in STAGE_DIR (the build tree's share/arena/web, where the library looks).
# On failure: a warning, no stamp (so the next build retries), and no stale page.
cmake_minimum_required(VERSION 3.16)
set(hidden_lock ${WEB_DIR}/node_modules/.package-lock.json)
set(installed FALSE)
if(EXISTS ${hidden_lock} AND ${hidden_lock} IS_NEWER_THAN ${WEB_DIR}/package-lock.json
   AND ${hidden_lock} IS_NEWER_THAN ${WEB_DIR}/package.json)
  set(installed TRUE)
endif()
if(NOT installed)
  message(STATUS "web: npm ci in ${WEB_DIR}")
  execute_process(COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error
                  WORKING_DIRECTORY ${WEB_DIR} RESULT_VARIABLE npm_result)
  if(NOT npm_result EQUAL 0)
    file(REMOVE ${WEB_DIR}/dist/report.html ${STAGE_DIR}/report.html ${STAMP})
    message(WARNING "arena: `npm ci` failed in ${WEB_DIR} (is the npm registry reachable?): the report page "
                    "is not built and `arena report` will say so. Re-run the build once npm works.")
    return()
  endif()
endif()
execute_process(COMMAND ${NODE} build.mjs WORKING_DIRECTORY ${WEB_DIR} RESULT_VARIABLE node_result)
if(NOT node_result EQUAL 0)
  file(REMOVE ${WEB_DIR}/dist/report.html ${STAGE_DIR}/report.html ${STAMP})
  message(WARNING "arena: `node build.mjs` failed in ${WEB_DIR}: the report page is not built.")
  return()
endif()
file(COPY ${WEB_DIR}/dist/report.html DESTINATION ${STAGE_DIR})
file(TOUCH ${STAMP})

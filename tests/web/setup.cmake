# The fixture of the browser tests: puppeteer-core installed from package-lock.json (only
# when node_modules is missing; never a browser download), and the office baked once.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DNPM=<npm> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
set(web "${SOURCE_DIR}/tests/web")
if(NOT EXISTS "${web}/node_modules/puppeteer-core/package.json")
  message(STATUS "installing the browser tests' node modules (npm ci)")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PUPPETEER_SKIP_DOWNLOAD=1 ${NPM} ci --no-audit --no-fund
    WORKING_DIRECTORY "${web}" RESULT_VARIABLE installed)
  if(NOT installed EQUAL 0)
    message(FATAL_ERROR "npm ci in ${web} failed (${installed})")
  endif()
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${SGRL}" bake "${SOURCE_DIR}/samples/office/office.tmj" -o "${WORK_DIR}/office.nav" --quiet
  RESULT_VARIABLE baked ERROR_VARIABLE error)
if(NOT baked EQUAL 0)
  message(FATAL_ERROR "baking the office failed: ${error}")
endif()

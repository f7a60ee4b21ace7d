# Browser tests of the viewer (`sgrl serve`, HTML replays): node scripts driving Debian's
# chromium through puppeteer-core (tests/web/package.json; `npm ci` runs once when
# node_modules is missing, with PUPPETEER_SKIP_DOWNLOAD: no browser is ever downloaded).
# Label "web"; not under the sanitizers or the clang build (they test the C++, and the
# browser is the same). Each test takes seconds.
find_program(SGRL_NODE node)
find_program(SGRL_NPM npm)
find_program(SGRL_CHROMIUM NAMES chromium chromium-browser)
if(NOT TARGET sgrl OR SGRL_SANITIZE OR NOT SGRL_NODE OR NOT SGRL_NPM OR NOT SGRL_CHROMIUM)
  message(STATUS "sgrl: browser tests off (need node, npm and chromium: make deps installs them)")
  return()
endif()
set(web_work "${CMAKE_CURRENT_BINARY_DIR}/web_work")
add_test(NAME web.setup COMMAND ${CMAKE_COMMAND} -DSGRL=$<TARGET_FILE:sgrl> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DNPM=${SGRL_NPM} -DWORK_DIR=${web_work} -P "${CMAKE_CURRENT_SOURCE_DIR}/setup.cmake")
set_tests_properties(web.setup PROPERTIES FIXTURES_SETUP sgrl_web LABELS web TIMEOUT 600 RESOURCE_LOCK sgrl_npm)
foreach(name viewer_live viewer_requests viewer_replay)
  add_test(NAME web.${name} COMMAND ${SGRL_NODE} "${CMAKE_CURRENT_SOURCE_DIR}/${name}.test.mjs")
  set_tests_properties(web.${name} PROPERTIES FIXTURES_REQUIRED sgrl_web LABELS web TIMEOUT 180
    ENVIRONMENT "SGRL=$<TARGET_FILE:sgrl>;CHROMIUM=${SGRL_CHROMIUM};NAV=${web_work}/office.nav;WORK_DIR=${web_work}/${name}")
endforeach()

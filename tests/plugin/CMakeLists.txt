# Tests of the C plugin from outside C++: a C program built by the C compiler alone, the
# library's exported symbols and SONAME, the Python package, and an install used through
# pkg-config and find_package. The C and Python tests drive the office that
# samples.bake_office bakes (fixture office_nav).

# The smoke program of plugin/examples: the header is plain C and the library links.
add_executable(test_plugin_c_smoke "${PROJECT_SOURCE_DIR}/plugin/examples/c_smoke.c")
# The C test: NPCs, obstacles, events and every misuse, in C99 with -pedantic.
add_executable(test_plugin_c plugin_c_test.c)
foreach(target IN ITEMS test_plugin_c_smoke test_plugin_c)
  target_link_libraries(${target} PRIVATE sgrl_plugin sgrl_warnings m)  # sgrl_warnings: the sanitizers too
  set_target_properties(${target} PROPERTIES LINKER_LANGUAGE C C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE $<$<C_COMPILER_ID:GNU,Clang>:-pedantic -Werror>)
endforeach()
add_test(NAME plugin.c_smoke COMMAND test_plugin_c_smoke)
if(SGRL_OFFICE_NAV)
  add_test(NAME plugin.c_api COMMAND test_plugin_c "${SGRL_OFFICE_NAV}")
  set_tests_properties(plugin.c_api PROPERTIES FIXTURES_REQUIRED office_nav PASS_REGULAR_EXPRESSION "all checks passed")
endif()

# Only sgrl_* symbols leave the library, every call of sgrl.h is among them, and the
# SONAME carries the ABI version.
add_test(NAME plugin.exports COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:sgrl_plugin>
  -DHEADER=${PROJECT_SOURCE_DIR}/plugin/include/sgrl/sgrl.h -DNM=${CMAKE_NM} -DREADELF=${CMAKE_READELF}
  -DABI_VERSION=${SGRL_ABI_VERSION} -P "${CMAKE_CURRENT_SOURCE_DIR}/exports.cmake")

# The Python package (plugin/python, ctypes only) with Debian's python3 and its unittest,
# and the crowd example, on the built library. Under the sanitizers python3 itself is not
# instrumented, so the ASan runtime is preloaded (it must come first) and leak checking is
# left off (the interpreter keeps memory until exit by design).
find_program(SGRL_PYTHON3 python3 HINTS /usr/bin)
if(SGRL_PYTHON3 AND SGRL_OFFICE_NAV)
  set(python_environment "SGRL_PLUGIN_LIBRARY=$<TARGET_FILE:sgrl_plugin>" "SGRL_TEST_NAV=${SGRL_OFFICE_NAV}"
    "PYTHONDONTWRITEBYTECODE=1")
  if(SGRL_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment "LD_PRELOAD=${asan_runtime}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  elseif(SGRL_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
      OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment "LD_PRELOAD=${asan_runtime}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  add_test(NAME plugin.python COMMAND ${SGRL_PYTHON3} -m unittest discover
    -s "${PROJECT_SOURCE_DIR}/plugin/python/tests" -t "${PROJECT_SOURCE_DIR}/plugin/python/tests" -v)
  add_test(NAME plugin.python_crowd COMMAND ${SGRL_PYTHON3} "${PROJECT_SOURCE_DIR}/plugin/python/examples/crowd.py"
    "${SGRL_OFFICE_NAV}" --agents 12 --seconds 120)
  set_tests_properties(plugin.python plugin.python_crowd PROPERTIES FIXTURES_REQUIRED office_nav
    ENVIRONMENT "${python_environment}")
  set_tests_properties(plugin.python_crowd PROPERTIES PASS_REGULAR_EXPRESSION "arrived [1-9]")
endif()

# Install into a scratch prefix and build C clients with pkg-config and find_package
# (seconds: the built tree is installed, not rebuilt). Needs the whole build installed,
# so not under the sanitizers (whose library a plain client could not link).
if(SGRL_OFFICE_NAV AND NOT SGRL_SANITIZE)
  add_test(NAME plugin.install COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_work -DCC=${CMAKE_C_COMPILER}
    -DNAV=${SGRL_OFFICE_NAV} -DREADELF=${CMAKE_READELF} -DABI_VERSION=${SGRL_ABI_VERSION}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -P "${CMAKE_CURRENT_SOURCE_DIR}/install.cmake")
  set_tests_properties(plugin.install PROPERTIES FIXTURES_REQUIRED office_nav TIMEOUT 300
    RESOURCE_LOCK sgrl_install)  # cmake --install writes the build's install_manifest.txt
endif()

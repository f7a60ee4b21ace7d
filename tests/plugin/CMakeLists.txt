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

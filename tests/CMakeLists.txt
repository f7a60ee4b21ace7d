# Tests mirror the library's layout: tests/<module>/*_test.cpp builds one executable
# per folder, linked against the library parts that folder tests.
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

set(SGRL_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
configure_file(support/test_config.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/test_config.h" @ONLY)

add_library(sgrl_test_support INTERFACE)
target_include_directories(sgrl_test_support INTERFACE
  "${CMAKE_CURRENT_BINARY_DIR}/generated" "${CMAKE_CURRENT_SOURCE_DIR}/support")

# sgrl_test_folder(<folder> LIBS <target>...): tests/<folder>/*_test.cpp -> test_<folder>.
function(sgrl_test_folder folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  if(NOT sources)
    return()
  endif()
  set(libs "")
  foreach(lib IN LISTS ARG_LIBS)
    if(TARGET ${lib})
      list(APPEND libs ${lib})
    endif()
  endforeach()
  add_executable(test_${folder} ${sources})
  target_link_libraries(test_${folder} PRIVATE ${libs} sgrl_test_support GTest::gtest_main sgrl_warnings)
  gtest_discover_tests(test_${folder} TEST_PREFIX "${folder}." DISCOVERY_MODE PRE_TEST
    PROPERTIES TIMEOUT 600)
endfunction()

sgrl_test_folder(math LIBS sgrl::runtime)
sgrl_test_folder(grid LIBS sgrl::runtime)
sgrl_test_folder(distance LIBS sgrl::runtime)
sgrl_test_folder(search LIBS sgrl::runtime sgrl_tools_import)
sgrl_test_folder(subgoal LIBS sgrl::runtime sgrl_tools_import)
sgrl_test_folder(physics LIBS sgrl::runtime)
sgrl_test_folder(robot LIBS sgrl::runtime)
sgrl_test_folder(policy LIBS sgrl::runtime)
sgrl_test_folder(import LIBS sgrl::runtime sgrl_tools_import nlohmann_json::nlohmann_json ZLIB::ZLIB zstd::libzstd_shared tinyxml2::tinyxml2 sgrl_stb)
sgrl_test_folder(render LIBS sgrl::runtime sgrl_tools_render sgrl_tools_import sgrl_stb)
sgrl_test_folder(train LIBS sgrl::runtime sgrl_tools_train sgrl_tools_import)
sgrl_test_folder(asset LIBS sgrl::runtime sgrl_tools_bake sgrl_tools_train sgrl_tools_import)
sgrl_test_folder(world LIBS sgrl::runtime sgrl_tools_bake sgrl_tools_train sgrl_tools_import)
# The golden scene again with glibc forced to its SSE2 math variants (docs/determinism.md):
# the hash must not move with the CPU features the C library picks.
if(TARGET test_world)
  add_test(NAME world.golden_with_sse2_libm COMMAND test_world --gtest_filter=NavWorldGolden.*)
  set_tests_properties(world.golden_with_sse2_libm PROPERTIES ENVIRONMENT "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX")
endif()

# The C plugin: tests/plugin/*_test.cpp check it against the C++ NavWorld (test_plugin);
# tests/plugin/CMakeLists.txt adds the C program, the exports, Python and install tests.
sgrl_test_folder(serve LIBS sgrl::runtime sgrl_tools_serve sgrl_tools_bake sgrl_tools_train sgrl_tools_import)
sgrl_test_folder(plugin LIBS sgrl_plugin sgrl::runtime sgrl_tools_bake sgrl_tools_train sgrl_tools_import)
add_subdirectory(plugin)

# Command-line tests: tests/cli/*.cmake scripts run `sgrl` and check its output and exit codes.
if(TARGET sgrl)
  file(GLOB cli_scripts CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake")
  foreach(script IN LISTS cli_scripts)
    get_filename_component(name "${script}" NAME_WE)
    add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND}
      -DSGRL=$<TARGET_FILE:sgrl> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DMAPS_DIR=${SGRL_SHARED_MAPS_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_work/${name}
      -P "${script}")
  endforeach()
endif()

# Embedding: a small game builds against sgrl through add_subdirectory and through
# find_package after an install (tests/embed/). Not under the sanitizers (it builds the
# runtime again without them).
if(TARGET sgrl AND NOT SGRL_SANITIZE)
  add_test(NAME embed.game COMMAND ${CMAKE_COMMAND}
    -DSGRL=$<TARGET_FILE:sgrl> -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embed_work -DCXX=${CMAKE_CXX_COMPILER}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/embed/embed.cmake")
  set_tests_properties(embed.game PROPERTIES TIMEOUT 900 LABELS embed RESOURCE_LOCK sgrl_install)
endif()

# Benchmarks: tests/bench/<name>.cpp -> bench_<name>. A short smoke run per benchmark
# joins ctest in optimised builds (timings are never asserted). A benchmark of fixed
# length (Iterations(1)) ignores --benchmark_min_time: its smoke run skips the longest.
set(SGRL_BENCH_SMOKE_FILTER_nav_world "--benchmark_filter=-agents:10000/")  # 10,000-agent frames: ~45 s
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE sgrl::runtime ${SGRL_TOOL_LIBRARIES}
    sgrl_test_support benchmark::benchmark sgrl_warnings)
  if(NOT SGRL_SANITIZE)
    add_test(NAME bench.${name}.smoke COMMAND bench_${name} --benchmark_min_time=0.001 ${SGRL_BENCH_SMOKE_FILTER_${name}})
    set_tests_properties(bench.${name}.smoke PROPERTIES TIMEOUT 600 LABELS bench)
  endif()
endforeach()
add_subdirectory(fuzz)
add_subdirectory(headers)
add_subdirectory(web)

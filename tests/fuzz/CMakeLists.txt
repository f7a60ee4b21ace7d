# Fuzz harnesses for the loaders of untrusted files: maps and policies (see
# docs/fuzzing.md). Each fuzz_<loader>.cpp defines LLVMFuzzerTestOneInput and asserts
# the loader's contract.
#  - Always: replay_<loader> = harness + replay_main.cpp, and the ctest test
#    fuzz.replay.<loader> replays corpus/<loader>/ (under ASan/UBSan in sanitizer builds).
#  - clang with SGRL_FUZZ=ON: fuzz_<loader>, a libFuzzer binary (-fsanitize=fuzzer,
#    address,undefined) over an instrumented copy of the importers (and, for nav_asset,
#    of the runtime modules the .nav loader uses), plus a ctest test
#    fuzz.corpus.<loader> that runs the corpus through it once.
if(NOT TARGET sgrl_tools_import OR NOT TARGET sgrl_tools_train)
  return()
endif()

option(SGRL_FUZZ "Build the libFuzzer targets fuzz_<loader> (clang only)" OFF)

file(GLOB harnesses CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
set(corpus_root "${CMAKE_CURRENT_SOURCE_DIR}/corpus")

foreach(harness IN LISTS harnesses)
  get_filename_component(name "${harness}" NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" loader "${name}")
  add_executable(replay_${loader} "${harness}" replay_main.cpp)
  target_include_directories(replay_${loader} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(replay_${loader} PRIVATE sgrl_tools_import sgrl_tools_train sgrl::runtime sgrl_warnings)
  add_test(NAME fuzz.replay.${loader} COMMAND replay_${loader} "${corpus_root}/${loader}")
  set_tests_properties(fuzz.replay.${loader} PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach()

if(NOT SGRL_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SGRL_FUZZ=ON needs clang (libFuzzer); the fuzz_<loader> targets are not built. "
                  "Configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang.")
  return()
endif()

# The importers and the policy reader again, with coverage instrumentation and
# sanitizers, so libFuzzer sees their branches. Same sources and link libraries as
# sgrl_tools_import plus train/policy_json.cpp (its imported targets are scoped to
# editor_tools/, so they are found again here).
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(zstd REQUIRED)
find_package(tinyxml2 REQUIRED)
set(fuzz_compile_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
get_target_property(import_sources sgrl_tools_import SOURCES)
get_target_property(import_libraries sgrl_tools_import LINK_LIBRARIES)
add_library(sgrl_tools_import_fuzz STATIC ${import_sources} "${PROJECT_SOURCE_DIR}/editor_tools/train/policy_json.cpp")
target_include_directories(sgrl_tools_import_fuzz PUBLIC "${PROJECT_SOURCE_DIR}/editor_tools")
target_link_libraries(sgrl_tools_import_fuzz PUBLIC ${import_libraries})
target_compile_options(sgrl_tools_import_fuzz PRIVATE ${fuzz_compile_flags})

# The .nav loader (fuzz_nav_asset) reads through the runtime's asset module and builds
# the graphs' query structures: those modules again, instrumented. Linked first, they
# define every symbol of the modules, so the plain copies in sgrl::runtime stay unused.
set(nav_fuzz_sources "")
foreach(module IN ITEMS grid distance search subgoal asset)
  get_target_property(module_sources sgrl_runtime_${module} SOURCES)
  list(APPEND nav_fuzz_sources ${module_sources})
endforeach()
add_library(sgrl_runtime_nav_fuzz STATIC ${nav_fuzz_sources})
target_include_directories(sgrl_runtime_nav_fuzz PUBLIC "${PROJECT_SOURCE_DIR}/runtime/include"
  PRIVATE "${PROJECT_SOURCE_DIR}/runtime/src")
target_link_libraries(sgrl_runtime_nav_fuzz PUBLIC sgrl::runtime ZLIB::ZLIB)
target_compile_options(sgrl_runtime_nav_fuzz PRIVATE ${fuzz_compile_flags})

foreach(harness IN LISTS harnesses)
  get_filename_component(name "${harness}" NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" loader "${name}")
  add_executable(fuzz_${loader} "${harness}")
  target_include_directories(fuzz_${loader} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(fuzz_${loader} PRIVATE ${fuzz_compile_flags})
  target_link_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer,address,undefined)
  if(loader STREQUAL "nav_asset")
    target_link_libraries(fuzz_${loader} PRIVATE sgrl_runtime_nav_fuzz)
  endif()
  target_link_libraries(fuzz_${loader} PRIVATE sgrl_tools_import_fuzz sgrl_warnings)
  # -runs=0 executes every corpus file once and mutates nothing (the folder is not written).
  add_test(NAME fuzz.corpus.${loader}
    COMMAND fuzz_${loader} -runs=0 -rss_limit_mb=512 -timeout=5 "${corpus_root}/${loader}")
  set_tests_properties(fuzz.corpus.${loader} PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach()

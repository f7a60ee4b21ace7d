# A game pulls sgrl in with add_subdirectory, and again through find_package after an
# install; both builds must succeed with none of the tools' or tests' dependencies
# looked up, and the game must load baked levels and plan paths with the runtime alone.
# The add_subdirectory build uses the standard fallbacks of sgrl/detail/portability.h
# (SGRL_NO_EXTENSIONS): its answers must equal those of the installed, normal build.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DBUILD_DIR=<sgrl's build> -DWORK_DIR=<scratch>
# -DCXX=<compiler>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

include("${CMAKE_CURRENT_LIST_DIR}/../support/run_step.cmake")  # run(<what> <command>...)

run("bake" "${SGRL}" bake "${SOURCE_DIR}/samples/office/office.tmj" -o "${WORK_DIR}/office.nav" --quiet)
run("bake" "${SGRL}" bake "${SOURCE_DIR}/samples/office/office.tmj" -o "${WORK_DIR}/office_two_level.nav" --quiet
    --graph two-level --robot-radius 0.3 --safety 0.2)
run("bake" "${SGRL}" bake "${SOURCE_DIR}/samples/office/office.tmj" -o "${WORK_DIR}/office_simple.nav" --quiet
    --graph simple --robot-radius 0.3 --safety 0.2)
set(levels "${WORK_DIR}/office.nav" "${WORK_DIR}/office_two_level.nav" "${WORK_DIR}/office_simple.nav")
set(game "${SOURCE_DIR}/tests/embed/game")
# Expect: the office's corners joined by a path of several subgoals.
function(check_game_output out)
  # (Matched without the line's ';', which would split the list.)
  string(REGEX MATCHALL "level 50 x 50, [^\n;]+ subgoals" levels_found "${out}")
  string(REGEX MATCHALL "path found, [0-9]+ waypoints" found "${out}")
  list(LENGTH levels_found level_count)
  list(LENGTH found count)
  if(NOT count EQUAL 3 OR NOT level_count EQUAL 3)
    message(FATAL_ERROR "the embedding game printed:\n${out}")
  endif()
endfunction()

# --- add_subdirectory ----------------------------------------------------------------------
run("configure (add_subdirectory)" "${CMAKE_COMMAND}" -S "${game}" -B "${WORK_DIR}/sub" -DSGRL_SOURCE_DIR=${SOURCE_DIR}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS=-DSGRL_NO_EXTENSIONS)
file(READ "${WORK_DIR}/sub/CMakeCache.txt" cache)
foreach(dependency GTest CLI11 nlohmann_json tinyxml2 zstd OpenSSL Eigen3 benchmark)
  if(cache MATCHES "\n${dependency}_DIR:PATH=")
    message(FATAL_ERROR "embedding sgrl looked up ${dependency}, a dependency of its tools or tests only")
  endif()
endforeach()
if(NOT cache MATCHES "SGRL_BUILD_TOOLS:BOOL=OFF" OR NOT cache MATCHES "SGRL_BUILD_TESTS:BOOL=OFF")
  message(FATAL_ERROR "tools and tests are not off by default when sgrl is embedded")
endif()
run("build (add_subdirectory)" "${CMAKE_COMMAND}" --build "${WORK_DIR}/sub" -j 2)
if(EXISTS "${WORK_DIR}/sub/bin" OR EXISTS "${WORK_DIR}/sub/sgrl/bin")
  message(FATAL_ERROR "embedding sgrl set output folders for the game's build")
endif()
run("game (add_subdirectory)" "${WORK_DIR}/sub/game" ${levels})
check_game_output("${last_out}")
set(fallback_out "${last_out}")

# --- install, then find_package --------------------------------------------------------------
run("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run("configure (find_package)" "${CMAKE_COMMAND}" -S "${game}" -B "${WORK_DIR}/pkg"
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run("build (find_package)" "${CMAKE_COMMAND}" --build "${WORK_DIR}/pkg" -j 2)
run("game (find_package)" "${WORK_DIR}/pkg/game" ${levels})
check_game_output("${last_out}")
if(NOT last_out STREQUAL fallback_out)
  message(FATAL_ERROR "the standard fallbacks (SGRL_NO_EXTENSIONS) answered differently:\n${fallback_out}\n"
                      "the normal build:\n${last_out}")
endif()

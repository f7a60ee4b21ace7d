# `sgrl run` scenes on the baked office: boxes dropped on the plan (Figure 7), seeded
# --pairs routes with the Table 3-5 summary, the --png picture and --agents crowds. Every
# claim is recomputed by support/run_scenes_check.py from geometry, the exported grids,
# the trajectory file or the decoded PNG.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")
find_program(PYTHON python3 REQUIRED)
set(CHECK "${CMAKE_CURRENT_LIST_DIR}/support/run_scenes_check.py")

function(check what)
  execute_process(COMMAND "${PYTHON}" "${CHECK}" ${what} ${ARGN} RESULT_VARIABLE ok ERROR_VARIABLE err)
  if(NOT ok EQUAL 0)
    message(FATAL_ERROR "check ${what} ${ARGN} failed:\n${err}")
  endif()
endfunction()

# run_json(<file> args...): sgrl run --json into <file>; exit 0 or 1 (arrived or not).
function(run_json file)
  run_sgrl(rc out err run ${ARGN} --json)
  if(NOT rc EQUAL 0 AND NOT rc EQUAL 1)
    message(FATAL_ERROR "sgrl run ${ARGN}: exit ${rc}\n${err}")
  endif()
  file(WRITE "${file}" "${out}")
endfunction()

set(NAV "${WORK_DIR}/office.nav")
expect_success(bake "${SOURCE_DIR}/samples/office/office.tmj" -o "${NAV}" --quiet)
expect_success(export "${NAV}" --layer grid -o "${WORK_DIR}/grid.csv")
expect_success(export "${NAV}" --layer alert -o "${WORK_DIR}/planning.csv")
set(ROUTE --from 3.5,3.5 --to 46.5,46.5)

# Boxes: on their plan segments, clear of subgoals, start and goal, with a passage beside
# them; the same seed drops them in the same places, other seeds elsewhere.
foreach(seed 0 1 2 3)
  run_json("${WORK_DIR}/boxes_${seed}.json" "${NAV}" ${ROUTE} --obstacles 3 --seed ${seed} --replan off)
  check(obstacles "${WORK_DIR}/boxes_${seed}.json" "${WORK_DIR}/grid.csv" 3)
endforeach()
check(placements_differ "${WORK_DIR}/boxes_0.json" "${WORK_DIR}/boxes_1.json" "${WORK_DIR}/boxes_2.json"
  "${WORK_DIR}/boxes_3.json")
run_json("${WORK_DIR}/boxes_1_again.json" "${NAV}" ${ROUTE} --obstacles 3 --seed 1 --replan off)
check(same "${WORK_DIR}/boxes_1.json" "${WORK_DIR}/boxes_1_again.json")
file(READ "${WORK_DIR}/boxes_1.json" boxes_1)
string(JSON placed GET "${boxes_1}" obstacles_placed)
if(NOT placed EQUAL 3)
  message(FATAL_ERROR "the office route has room for 3 boxes, ${placed} were dropped")
endif()
# Boxes too big for any segment of the plan: none dropped (fewer where no place exists).
run_json("${WORK_DIR}/boxes_big.json" "${NAV}" ${ROUTE} --obstacles 3 --obstacle-size 30,30)
file(READ "${WORK_DIR}/boxes_big.json" big)
string(JSON big_placed GET "${big}" obstacles_placed)
if(NOT big_placed EQUAL 0)
  message(FATAL_ERROR "30 x 30 boxes were dropped on the office route: ${big_placed}")
endif()
# Narrow boxes fit more places; every one still keeps its passage.
run_json("${WORK_DIR}/boxes_many.json" "${NAV}" ${ROUTE} --obstacles 12 --obstacle-size 1,0.5 --seed 4)
check(obstacles "${WORK_DIR}/boxes_many.json" "${WORK_DIR}/grid.csv" 12)

# The picture: blue SSG path, black trajectory, grey boxes, at the automatic scale.
run_json("${WORK_DIR}/picture.json" "${NAV}" ${ROUTE} --obstacles 3 --seed 1 --png "${WORK_DIR}/run.png"
  --trajectory "${WORK_DIR}/picture.csv")
check(png "${WORK_DIR}/run.png" "${WORK_DIR}/picture.json" "${WORK_DIR}/picture.csv" "${WORK_DIR}/planning.csv" 50)
# A close-up (--png-view): the first box, 12 x 8 world units round it.
execute_process(COMMAND "${PYTHON}" "${CHECK}" view_round_box "${WORK_DIR}/picture.json" OUTPUT_VARIABLE view
  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE view_ok)
if(NOT view_ok EQUAL 0)
  message(FATAL_ERROR "no box in ${WORK_DIR}/picture.json to view")
endif()
run_json("${WORK_DIR}/view.json" "${NAV}" ${ROUTE} --obstacles 3 --seed 1 --png "${WORK_DIR}/view.png"
  --png-view ${view})
check(png_view "${WORK_DIR}/view.png" "${WORK_DIR}/view.json" "${view}")

# Pairs: plannable cell centres of the largest region, at least --min-length apart, SSG
# length equal to grid A*'s; the summary's means are the rows' means.
run_json("${WORK_DIR}/pairs.json" "${NAV}" --pairs 6 --min-length 20 --seed 2)
check(pairs "${WORK_DIR}/pairs.json" "${WORK_DIR}/planning.csv" 6 20)
run_json("${WORK_DIR}/pairs_again.json" "${NAV}" --pairs 6 --min-length 20 --seed 2)
check(same "${WORK_DIR}/pairs.json" "${WORK_DIR}/pairs_again.json")
# Each route runs in a fresh world: route 4 alone (--from/--to) drives the same trajectory.
file(READ "${WORK_DIR}/pairs.json" pairs)
string(JSON fx GET "${pairs}" routes 4 from 0)
string(JSON fy GET "${pairs}" routes 4 from 1)
string(JSON tx GET "${pairs}" routes 4 to 0)
string(JSON ty GET "${pairs}" routes 4 to 1)
string(JSON route_sha GET "${pairs}" routes 4 trajectory_sha256)
run_json("${WORK_DIR}/alone.json" "${NAV}" --from ${fx},${fy} --to ${tx},${ty})
file(READ "${WORK_DIR}/alone.json" alone)
string(JSON alone_sha GET "${alone}" trajectory_sha256)
if(NOT alone_sha STREQUAL route_sha)
  message(FATAL_ERROR "route 4 of --pairs drove ${route_sha}, the same route alone ${alone_sha}")
endif()

# A crowd: agents never overlap, at the start or later; the same seed, the same run.
run_json("${WORK_DIR}/crowd.json" "${NAV}" --agents 6 --seed 3 --max-seconds 40 --trajectory "${WORK_DIR}/crowd.csv")
check(crowd "${WORK_DIR}/crowd.json" "${WORK_DIR}/crowd.csv" 6)
run_json("${WORK_DIR}/crowd_again.json" "${NAV}" --agents 6 --seed 3 --max-seconds 40)
file(READ "${WORK_DIR}/crowd.json" crowd)
file(READ "${WORK_DIR}/crowd_again.json" crowd_again)
string(JSON sha_a GET "${crowd}" trajectory_sha256)
string(JSON sha_b GET "${crowd_again}" trajectory_sha256)
if(NOT sha_a STREQUAL sha_b)
  message(FATAL_ERROR "two crowds with seed 3 moved differently: ${sha_a} vs ${sha_b}")
endif()

# Bad input: one line naming the option and the fix, exit 2.
expect_bad_input("--obstacles -1 is not valid" run "${NAV}" ${ROUTE} --obstacles -1)
expect_bad_input("--obstacle-size '2' is not valid" run "${NAV}" ${ROUTE} --obstacles 1 --obstacle-size 2)
expect_bad_input("--obstacle-size '0,2' is not valid" run "${NAV}" ${ROUTE} --obstacles 1 --obstacle-size 0,2)
expect_bad_input("--agents 0 is not valid" run "${NAV}" --agents 0)
expect_bad_input("needs --seed" run "${NAV}" --agents 3)
expect_bad_input("leave out --from and --to" run "${NAV}" --agents 3 --seed 1 ${ROUTE})
expect_bad_input("leave out --from and --to" run "${NAV}" --pairs 3 ${ROUTE})
expect_bad_input("lower --min-length" run "${NAV}" --pairs 3 --min-length 500)
expect_bad_input("--pairs -2 is not valid" run "${NAV}" --pairs -2)
expect_bad_input("--from is required" run "${NAV}")
expect_bad_input("--min-length applies to" run "${NAV}" ${ROUTE} --min-length 5)
message(STATUS "sgrl run scenes: boxes on the plan with passages, pairs on one region, picture, crowd")

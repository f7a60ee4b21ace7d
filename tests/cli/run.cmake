# `sgrl run` end to end on the baked office: the NPC arrives, never overlaps anything, and
# the report agrees with independent truth: `sgrl path` for the SSG length, the trajectory
# file for arrival, speed and length, and a second run for the trajectory hash.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")
find_program(PYTHON python3 REQUIRED)

set(NAV "${WORK_DIR}/office.nav")
expect_success(bake "${SOURCE_DIR}/samples/office/office.tmj" -o "${NAV}" --quiet)

expect_success(run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --json --trajectory "${WORK_DIR}/trajectory.csv")
set(report "${last_out}")
foreach(key arrived collisions obstacles_placed sim_seconds decisions trajectory_length ssg_path_length
            action_switching_frequency h_time_us replans trajectory_sha256)
  string(JSON value ERROR_VARIABLE missing GET "${report}" ${key})
  if(missing)
    message(FATAL_ERROR "run --json lacks key '${key}':\n${report}")
  endif()
endforeach()
string(JSON arrived GET "${report}" arrived)
string(JSON collisions GET "${report}" collisions)
string(JSON ssg GET "${report}" ssg_path_length)
string(JSON sha GET "${report}" trajectory_sha256)
if(NOT arrived OR NOT collisions EQUAL 0)
  message(FATAL_ERROR "the NPC did not cross the office cleanly:\n${report}")
endif()

# The SSG path length is the one `sgrl path` finds between the same points.
expect_success(path "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --json)
string(JSON path_length GET "${last_out}" length_world)
execute_process(COMMAND "${PYTHON}" -c "import sys; sys.exit(0 if abs(${ssg} - ${path_length}) < 1e-9 else 1)"
  RESULT_VARIABLE same_length)
if(NOT same_length EQUAL 0)
  message(FATAL_ERROR "run reports SSG length ${ssg}, sgrl path finds ${path_length}")
endif()

# The trajectory file: starts at the start, ends within the 0.5 final tolerance of the goal,
# no 0.1 s step longer than the forward speed allows (0.5 units/s), its length and step
# count as reported.
execute_process(COMMAND "${PYTHON}" -c "
import csv, json, math, sys
rows = [tuple(map(float, r)) for r in list(csv.reader(open(sys.argv[1])))[1:]]
report = json.loads(sys.argv[2])
t, x, y, th = zip(*rows)
assert (x[0], y[0]) == (3.5, 3.5), rows[0]
assert math.hypot(x[-1] - 46.5, y[-1] - 46.5) < 0.5, rows[-1]
steps = [math.hypot(x[i + 1] - x[i], y[i + 1] - y[i]) for i in range(len(rows) - 1)]
assert max(steps) <= 0.05 + 1e-12, max(steps)
assert abs(sum(steps) - report['trajectory_length']) < 1e-9, (sum(steps), report['trajectory_length'])
assert abs((len(rows) - 1) * 0.1 - report['sim_seconds']) < 1e-9, (len(rows), report['sim_seconds'])
" "${WORK_DIR}/trajectory.csv" "${report}" RESULT_VARIABLE csv_ok ERROR_VARIABLE csv_err)
if(NOT csv_ok EQUAL 0)
  message(FATAL_ERROR "the trajectory file disagrees with the report:\n${csv_err}")
endif()

# Deterministic: the same run gives the same trajectory bytes; the SA-only baseline another.
expect_success(run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --json)
string(JSON again GET "${last_out}" trajectory_sha256)
if(NOT again STREQUAL sha)
  message(FATAL_ERROR "two identical runs gave different trajectories: ${sha} vs ${again}")
endif()
run_sgrl(rc out err run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --json --sa-only)
string(JSON sa_sha GET "${out}" trajectory_sha256)
if(sa_sha STREQUAL sha)
  message(FATAL_ERROR "the SA-only run drove exactly the SA+OA trajectory")
endif()

# A time limit too short: exit 1, not arrived.
run_sgrl(rc out err run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --max-seconds 5 --json)
string(JSON short_arrived GET "${out}" arrived)
if(NOT rc EQUAL 1 OR short_arrived)
  message(FATAL_ERROR "a 5 s limit: exit ${rc}, expected 1 and not arrived\n${out}")
endif()

# Bad input: one line naming the option and the fix.
expect_bad_input("--from 'x' is not valid" run "${NAV}" --from x --to 46.5,46.5)
expect_bad_input("overlaps the map" run "${NAV}" --from 0.2,0.2 --to 46.5,46.5)
expect_bad_input("does not exist" run "${WORK_DIR}/missing.nav" --from 3.5,3.5 --to 46.5,46.5)
expect_bad_input("--png-view '5,5,1,9' is not valid" run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --png x.png
  --png-view 5,5,1,9)
expect_bad_input("--stuck-radius is not valid" run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --stuck-radius 0)
expect_bad_input("--safe-distance is not valid" run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --safe-distance 0)
expect_bad_input("--lane-offset is not valid" run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --lane-offset inf)
expect_bad_input("--agent 'fast' is not valid" run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --agent fast)
expect_bad_input("--hand-over 'never' is not valid" run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --hand-over never)
expect_bad_input("--subgoal-tolerance is not valid" run "${NAV}" --from 3.5,3.5 --to 46.5,46.5
  --subgoal-tolerance -1)
expect_bad_input("--look-ahead-margin is not valid" run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --agent tight
  --look-ahead-margin nan)

# --agent tight is exactly its options given one by one (tightSpacesAgentDef()); an option
# given explicitly wins over it; and it drives another trajectory than the paper's agent.
expect_success(run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --json --agent tight)
string(JSON tight_sha GET "${last_out}" trajectory_sha256)
string(JSON tight_collisions GET "${last_out}" collisions)
expect_success(run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --json --look-ahead --look-ahead-margin 0 --straighten --hold-course
  --hand-over blocked-way --subgoal-tolerance 0.5)
string(JSON spelled_sha GET "${last_out}" trajectory_sha256)
expect_success(run "${NAV}" --from 3.5,3.5 --to 46.5,46.5 --json --agent tight --subgoal-tolerance 1.5)
string(JSON overridden_sha GET "${last_out}" trajectory_sha256)
if(NOT tight_sha STREQUAL spelled_sha OR tight_sha STREQUAL sha OR tight_sha STREQUAL overridden_sha
   OR NOT tight_collisions EQUAL 0)
  message(FATAL_ERROR "--agent tight ${tight_sha} (${tight_collisions} blocked), its options spelled out "
                      "${spelled_sha}, with --subgoal-tolerance 1.5 ${overridden_sha}, paper ${sha}")
endif()
message(STATUS "sgrl run: arrived, 0 collisions, SSG ${ssg} = sgrl path, trajectory ${sha}")

# `sgrl bake --train-policies`: the same inputs give the same bytes; the report lists the
# bake's own OA policy and one candidate per seed, and names the best by the documented
# score (checked here from the listed figures); the asset holds the chosen policy: its OA
# section equals a plain bake's exactly when the bake's own policy was chosen; the
# provenance records the choice; bad flags are one line naming the flag.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")
find_program(PYTHON python3 REQUIRED)

set(MAP "${SOURCE_DIR}/samples/dungeon/dungeon.map")
set(SIZE --robot-radius 0.35 --safety 0.1 --clearance faces)
set(TRAIN --train-policies --seeds 3 --train-samples 3000 --train-routes 4 --train-obstacles 2)
expect_success(bake "${MAP}" ${SIZE} -o "${WORK_DIR}/plain.nav" --json --quiet)
set(plain "${last_out}")
expect_success(bake "${MAP}" ${SIZE} ${TRAIN} -o "${WORK_DIR}/a.nav" --json --quiet)
set(trained "${last_out}")
expect_success(bake "${MAP}" ${SIZE} ${TRAIN} -o "${WORK_DIR}/b.nav" --json --quiet)
file(SHA256 "${WORK_DIR}/a.nav" a)
file(SHA256 "${WORK_DIR}/b.nav" b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "two bakes with --train-policies differ: ${a} / ${b}")
endif()

execute_process(COMMAND "${PYTHON}" -c "
import json, sys
plain, trained = json.loads(sys.argv[1]), json.loads(sys.argv[2])
record = trained['policy_training']
cands = record['candidates']
assert [c['source'] for c in cands] == ['bake', 'level seed 1', 'level seed 2', 'level seed 3'], cands
best = 0
for i, c in enumerate(cands):
    b = cands[best]
    key = lambda x: (-x['arrived'], x['blocked_moves'], x['mean_switching'])
    if key(c) < key(b): best = i
assert record['chosen'] == cands[best]['source'], (record['chosen'], cands)
assert all(0 <= c['arrived'] <= 4 for c in cands), cands
crc = lambda report: [s['crc32'] for s in report['sections'] if s['type'] == 'OAPL'][0]
same = crc(plain) == crc(trained)
assert same == (best == 0), ('OA section same as the plain bake', same, 'chosen', record['chosen'])
print(record['chosen'])
" "${plain}" "${trained}" RESULT_VARIABLE checked OUTPUT_VARIABLE chosen ERROR_VARIABLE why)
if(NOT checked EQUAL 0)
  message(FATAL_ERROR "--train-policies report:\n${why}\n${trained}")
endif()
expect_success(inspect "${WORK_DIR}/a.nav")
if(NOT last_out MATCHES "policy_training")
  message(FATAL_ERROR "inspect does not show the policy_training provenance:\n${last_out}")
endif()

expect_bad_input("--seeds 0 is not valid" bake "${MAP}" ${SIZE} --train-policies --seeds 0 -o "${WORK_DIR}/x.nav")
expect_bad_input("--train-agent 'slow' is not valid" bake "${MAP}" ${SIZE} --train-policies --train-agent slow
  -o "${WORK_DIR}/x.nav")
string(STRIP "${chosen}" chosen)
message(STATUS "sgrl bake --train-policies: deterministic, chose ${chosen}")

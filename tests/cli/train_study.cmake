# `sgrl train` and `sgrl study` end to end: the same seed writes a byte-identical policy
# file, a small study gives ratios in [0, 1] and the same JSON with 1 and 2 jobs, the
# course picture is a PNG, and bad input gets one "error:" line with exit code 2.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")
set(OFFICE "${SOURCE_DIR}/samples/office/office.tmj")

# --- train: same seed, same bytes; another seed, other bytes ----------------------------
foreach(name a b)
  expect_success(train --mdp oa --map random --reward concise --penalty --samples 3000 --seed 3 --quiet
            --office "${OFFICE}" -o "${WORK_DIR}/oa_${name}.json")
endforeach()
expect_success(train --mdp oa --map random --reward concise --penalty --samples 3000 --seed 4 --quiet
          --office "${OFFICE}" -o "${WORK_DIR}/oa_c.json")
file(READ "${WORK_DIR}/oa_a.json" a)
file(READ "${WORK_DIR}/oa_b.json" b)
file(READ "${WORK_DIR}/oa_c.json" c)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the same seed wrote different policy files")
endif()
if(a STREQUAL c)
  message(FATAL_ERROR "different seeds wrote the same policy file")
endif()

# --- train --initial-policy random: seeded as well, and recorded in the file ------------
foreach(name r1 r2)
  expect_success(train --mdp oa --map random --reward concise --penalty --samples 3000 --seed 3 --quiet
            --initial-policy random --office "${OFFICE}" -o "${WORK_DIR}/oa_${name}.json")
endforeach()
file(READ "${WORK_DIR}/oa_r1.json" r1)
file(READ "${WORK_DIR}/oa_r2.json" r2)
if(NOT r1 STREQUAL r2)
  message(FATAL_ERROR "--initial-policy random: the same seed wrote different policy files")
endif()
string(JSON first_policy GET "${a}" training initial_policy)
string(JSON random_policy GET "${r1}" training initial_policy)
if(NOT first_policy STREQUAL "first" OR NOT random_policy STREQUAL "random")
  message(FATAL_ERROR "training.initial_policy: '${first_policy}' by default, '${random_policy}' with random")
endif()
string(JSON mdp GET "${a}" mdp)
string(JSON samples GET "${a}" training samples)
string(JSON weights LENGTH "${a}" weights)
if(NOT mdp STREQUAL "oa" OR NOT samples EQUAL 3000 OR NOT weights EQUAL 3)
  message(FATAL_ERROR "policy file: mdp ${mdp}, samples ${samples}, weight blocks ${weights}")
endif()

# --- train --json on the office map, SA ------------------------------------------------
expect_success(train --mdp sa --map office --samples 2000 --seed 1 --json --office "${OFFICE}" -o "${WORK_DIR}/sa.json")
string(JSON iterations GET "${last_out}" iterations)
if(iterations LESS 1 OR iterations GREATER 20)
  message(FATAL_ERROR "train --json: iterations ${iterations}")
endif()

# --- study: ratios in [0, 1], the same with 1 and 2 jobs, a course picture --------------
foreach(jobs 1 2)
  expect_success(study --trainings 2 --samples 3000 --map random --reward concise --penalty --json --jobs ${jobs}
            --office "${OFFICE}" --sa "${WORK_DIR}/sa.json" --png "${WORK_DIR}/run.png")
  set(study_${jobs} "${last_out}")
endforeach()
foreach(key success_ratio low_switching_ratio mean_iterations sa_only_success)
  string(JSON v1 GET "${study_1}" ${key})
  string(JSON v2 GET "${study_2}" ${key})
  if(NOT v1 STREQUAL v2)
    message(FATAL_ERROR "study ${key}: ${v1} with 1 job, ${v2} with 2 jobs")
  endif()
endforeach()
foreach(key success_ratio low_switching_ratio)
  string(JSON v GET "${study_1}" ${key})
  if(v LESS 0 OR v GREATER 1)
    message(FATAL_ERROR "study ${key} = ${v} is outside [0, 1]")
  endif()
endforeach()
string(JSON trainings GET "${study_1}" trainings)
if(NOT trainings EQUAL 2)
  message(FATAL_ERROR "study trainings = ${trainings}")
endif()
file(READ "${WORK_DIR}/run.png" png_head LIMIT 8 HEX)
if(NOT png_head STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "study --png did not write a PNG (${png_head})")
endif()

# --- bad input -------------------------------------------------------------------------
expect_bad_input("--mdp" train --mdp xy -o "${WORK_DIR}/x.json" --quiet)
expect_bad_input("--reward" train --reward dense -o "${WORK_DIR}/x.json" --quiet)
expect_bad_input("--variant" train --variant fancy -o "${WORK_DIR}/x.json" --quiet)
expect_bad_input("--initial-policy" train --initial-policy zero -o "${WORK_DIR}/x.json" --quiet)
expect_bad_input("--samples" train --samples 0 -o "${WORK_DIR}/x.json" --quiet)
expect_bad_input("missing.map" train --map "${WORK_DIR}/missing.map" -o "${WORK_DIR}/x.json" --quiet)
expect_bad_input("--trainings" study --trainings 0 --quiet)
expect_bad_input("--sa" study --trainings 1 --samples 500 --quiet --office "${OFFICE}" --sa "${WORK_DIR}/oa_a.json")

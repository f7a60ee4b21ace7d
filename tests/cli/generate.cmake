# `sgrl generate dungeon`: the same seed writes the same bytes, another seed another map;
# the file is a MovingAI map that bakes for an NPC of radius 0.35 tiles; bad input is one
# line naming the option or field.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")

expect_success(generate dungeon --seed 5 -o "${WORK_DIR}/a.map")
if(NOT last_out MATCHES "64 x 48 tiles")
  message(FATAL_ERROR "generate did not report the map's size:\n${last_out}")
endif()
expect_success(generate dungeon --seed 5 -o "${WORK_DIR}/b.map")
expect_success(generate dungeon --seed 6 -o "${WORK_DIR}/c.map")
file(SHA256 "${WORK_DIR}/a.map" a)
file(SHA256 "${WORK_DIR}/b.map" b)
file(SHA256 "${WORK_DIR}/c.map" c)
if(NOT a STREQUAL b OR a STREQUAL c)
  message(FATAL_ERROR "seed 5 twice: ${a} / ${b}; seed 6: ${c}")
endif()
# The committed sample is seed 7 at the default settings.
expect_success(generate dungeon --seed 7 -o "${WORK_DIR}/sample.map")
file(SHA256 "${WORK_DIR}/sample.map" sample)
file(SHA256 "${SOURCE_DIR}/samples/dungeon/dungeon.map" committed)
if(NOT sample STREQUAL committed)
  message(FATAL_ERROR "sgrl generate dungeon --seed 7 no longer makes samples/dungeon/dungeon.map")
endif()
expect_success(bake "${WORK_DIR}/a.map" --robot-radius 0.35 --safety 0.1 --clearance faces -o "${WORK_DIR}/a.nav"
  --quiet)
expect_success(run "${WORK_DIR}/a.nav" --pairs 3 --min-length 15 --seed 1 --agent tight --json)

expect_bad_input("unknown map kind 'maze'" generate maze -o "${WORK_DIR}/x.map")
expect_bad_input("corridorWidth" generate dungeon --corridor-width 9 -o "${WORK_DIR}/x.map")
expect_bad_input("room fits" generate dungeon --width 16 --height 16 --min-room-side 12 --max-room-side 12
  -o "${WORK_DIR}/x.map")
message(STATUS "sgrl generate: deterministic, bakes, drives")

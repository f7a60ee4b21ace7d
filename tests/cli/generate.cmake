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
# sgrl run sizes its agents to the level's baked robot radius unless --radius is given.
expect_success(run "${WORK_DIR}/a.nav" --pairs 3 --min-length 15 --seed 1 --agent tight --json)
string(JSON baked_radius GET "${last_out}" agent_radius)
expect_success(run "${WORK_DIR}/a.nav" --pairs 1 --min-length 15 --seed 1 --agent tight --json --radius 0.3)
string(JSON given_radius GET "${last_out}" agent_radius)
if(NOT baked_radius EQUAL 0.35 OR NOT given_radius EQUAL 0.3)
  message(FATAL_ERROR "agent radius ${baked_radius} by default (baked 0.35), ${given_radius} with --radius 0.3")
endif()
expect_bad_input("--radius is not valid" run "${WORK_DIR}/a.nav" --pairs 1 --radius -1)

# `sgrl generate random`: seeded random obstacles and a scenario from our own grid
# Dijkstra, which every graph kind (and grid A*) must match exactly.
expect_success(generate random --width 48 --height 40 --obstacles 0.25 --seed 3 -o "${WORK_DIR}/r.map"
  --scen "${WORK_DIR}/r.map.scen" --scen-starts 12 --goals-per-start 5)
if(NOT last_out MATCHES "48 x 40 tiles, 1440 free" OR NOT last_out MATCHES "60 queries")
  message(FATAL_ERROR "generate random did not report the map and the scenario:\n${last_out}")
endif()
expect_success(generate random --width 48 --height 40 --obstacles 0.25 --seed 3 -o "${WORK_DIR}/r2.map"
  --scen "${WORK_DIR}/r2.map.scen" --scen-starts 12 --goals-per-start 5)
file(SHA256 "${WORK_DIR}/r.map" r1)
file(SHA256 "${WORK_DIR}/r2.map" r2)
file(READ "${WORK_DIR}/r.map.scen" scen1)
file(READ "${WORK_DIR}/r2.map.scen" scen2)
string(REPLACE "r2.map" "r.map" scen2 "${scen2}")
if(NOT r1 STREQUAL r2 OR NOT scen1 STREQUAL scen2)
  message(FATAL_ERROR "generate random --seed 3 twice wrote different files")
endif()
foreach(graph simple two-level hierarchy)
  expect_success(scen "${WORK_DIR}/r.map" "${WORK_DIR}/r.map.scen" --graph ${graph} --astar --json)
  string(JSON mismatches GET "${last_out}" mismatches)
  string(JSON queries GET "${last_out}" queries)
  string(JSON bytes GET "${last_out}" bytes_per_cell)
  if(NOT mismatches EQUAL 0 OR NOT queries EQUAL 60 OR NOT bytes GREATER 0)
    message(FATAL_ERROR "--graph ${graph}: ${mismatches} mismatches in ${queries} queries, ${bytes} bytes per cell")
  endif()
endforeach()
expect_bad_input("--obstacles" generate random --obstacles 1 -o "${WORK_DIR}/x.map")
expect_bad_input("unknown map kind 'maze'" generate maze -o "${WORK_DIR}/x.map")
expect_bad_input("corridorWidth" generate dungeon --corridor-width 9 -o "${WORK_DIR}/x.map")
expect_bad_input("room fits" generate dungeon --width 16 --height 16 --min-room-side 12 --max-room-side 12
  -o "${WORK_DIR}/x.map")
message(STATUS "sgrl generate: deterministic, bakes, drives")

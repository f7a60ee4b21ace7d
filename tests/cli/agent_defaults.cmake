# The default agent by kind of map (import/agent_defaults.h): a tilemap (LDtk, Tiled) gets an
# agent sized for tiles (radius 1/3, safety 1/10 of a tile), so its one-cell doors stay open; the
# paper's agent (0.3 + 0.9) closes them; a Tiled map whose property sgrl_agent_size says "paper"
# (the office) and other kinds of map (MovingAI) keep the paper's agent; given values win; bake
# --json and inspect say which applied and why. Truth: the
# doors of tests/data/ldtk/dungeon.ldtk (make_dungeon.py): the left room of Entrance
# reaches the right rooms only through the one-cell doors in column 10 and row 7.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")
find_program(PYTHON python3 REQUIRED)

set(PROJECT_FILE "${SOURCE_DIR}/tests/data/ldtk/dungeon.ldtk")

# bake_agent(<name> <radius> <radius from> <safety> <safety from> args...): the sizes are
# Python expressions (1/3 of a tile is "1/3"), compared within 1e-12.
function(bake_agent name radius radius_from safety safety_from)
  expect_success(bake ${ARGN} -o "${WORK_DIR}/${name}.nav" --quiet --json)
  execute_process(COMMAND "${PYTHON}" -c "
import json, sys
alert = json.loads(sys.argv[1])['alert']
want = {'robot_radius': eval(sys.argv[2]), 'safety_distance': eval(sys.argv[4])}
assert all(abs(alert[k] - v) < 1e-12 for k, v in want.items()), (alert, want)
assert alert['robot_radius_from'] == sys.argv[3] and alert['safety_distance_from'] == sys.argv[5], alert
" "${last_out}" "${radius}" "${radius_from}" "${safety}" "${safety_from}" RESULT_VARIABLE ok ERROR_VARIABLE why)
  if(NOT ok EQUAL 0)
    message(FATAL_ERROR "${name}: the bake report's agent differs:\n${why}")
  endif()
endfunction()

# route(<nav> <expected status>): from the left room (2.5, 6.5) to the top-right room (17.5, 2.5).
function(route nav expected)
  expect_success(path "${nav}" --from 2.5,6.5 --to 17.5,2.5 --json)
  string(JSON status GET "${last_out}" status)
  if(NOT status STREQUAL expected)
    message(FATAL_ERROR "${nav}: route ${status}, expected ${expected}")
  endif()
endfunction()

bake_agent(tile 1/3 tile 0.1 tile "${PROJECT_FILE}" --ldtk-level Entrance)
route("${WORK_DIR}/tile.nav" found)
bake_agent(paper 0.3 paper 0.9 paper "${PROJECT_FILE}" --ldtk-level Entrance --agent-size paper)
route("${WORK_DIR}/paper.nav" unreachable)
bake_agent(given 0.2 given 0.1 tile "${PROJECT_FILE}" --ldtk-level Entrance --robot-radius 0.2)
# --units cells after --downsample 2: a tile is half a cell, so the agent halves too.
bake_agent(half 1/6 tile 0.05 tile "${PROJECT_FILE}" --ldtk-level Cellar --downsample 2
           --units cells)
# Other kinds keep the paper's agent unless asked: the Tiled office (and so the demo), MovingAI.
bake_agent(office 0.3 paper 0.9 paper "${SOURCE_DIR}/samples/office/office.tmj")
bake_agent(office_tmx 0.3 paper 0.9 paper "${SOURCE_DIR}/samples/office/office.tmx")
bake_agent(movingai 0.3 paper 0.9 paper "${SOURCE_DIR}/tests/data/movingai/rmtst01.map")
bake_agent(shooter 1/3 tile 0.1 tile "${SOURCE_DIR}/tests/data/tiled/shooter.tmj" --collision-layer Obstacles
           --collision-objects wall)
bake_agent(shooter_tmx 1/3 tile 0.1 tile "${SOURCE_DIR}/tests/data/tiled/shooter.tmx" --collision-layer Obstacles
           --collision-objects wall)
bake_agent(forest 1/3 tile 0.1 tile "${SOURCE_DIR}/tests/data/tiled/forest.tmj")
# --agent-size wins over the map's property, both ways.
bake_agent(office_tile 1/3 tile 0.1 tile "${SOURCE_DIR}/samples/office/office.tmj" --agent-size tile)
bake_agent(forest_paper 0.3 paper 0.9 paper "${SOURCE_DIR}/tests/data/tiled/forest.tmj" --agent-size paper)

# The reason is reported: the office by its property, a Tiled map by being a tilemap, MovingAI by its kind.
function(expect_reason file reason)
  expect_success(bake "${file}" -o "${WORK_DIR}/reason.nav" --quiet --json ${ARGN})
  string(JSON got GET "${last_out}" alert agent_size_reason)
  if(NOT got STREQUAL reason)
    message(FATAL_ERROR "${file}: agent_size_reason '${got}', expected '${reason}'")
  endif()
endfunction()
expect_reason("${SOURCE_DIR}/samples/office/office.tmx" "map property sgrl_agent_size")
expect_reason("${SOURCE_DIR}/tests/data/tiled/forest.tmj" "tilemap")
expect_reason("${SOURCE_DIR}/tests/data/movingai/rmtst01.map" "map kind")
expect_reason("${SOURCE_DIR}/tests/data/tiled/forest.tmj" "--agent-size" --agent-size paper)

# A Tiled map declaring its size: the property is read from .tmj and .tmx, a bad value names it.
file(READ "${SOURCE_DIR}/samples/office/office.tmj" office_json)
string(REPLACE "\"value\": \"paper\"" "\"value\": \"tile\"" tile_json "${office_json}")
file(WRITE "${WORK_DIR}/office-tile.tmj" "${tile_json}")
bake_agent(declared_tile 1/3 tile 0.1 tile "${WORK_DIR}/office-tile.tmj")
string(REPLACE "\"value\": \"paper\"" "\"value\": \"huge\"" bad_json "${office_json}")
file(WRITE "${WORK_DIR}/office-bad.tmj" "${bad_json}")
expect_bad_input("office-bad.tmj: map property 'sgrl_agent_size': 'huge' is not an agent size; expected 'tile' (an \
NPC sized for the tiles) or 'paper'"
                 bake "${WORK_DIR}/office-bad.tmj" -o "${WORK_DIR}/x.nav" --quiet)
file(READ "${SOURCE_DIR}/samples/office/office.tmx" office_xml)
string(REPLACE "name=\"sgrl_agent_size\" value=\"paper\"" "name=\"sgrl_agent_size\" value=\"auto\"" bad_xml
       "${office_xml}")
file(WRITE "${WORK_DIR}/office-bad.tmx" "${bad_xml}")
expect_bad_input("office-bad.tmx: map property 'sgrl_agent_size': 'auto' is not an agent size"
                 bake "${WORK_DIR}/office-bad.tmx" -o "${WORK_DIR}/x.nav" --quiet)

# inspect says so for the tile-sized level only.
expect_success(inspect "${WORK_DIR}/tile.nav")
if(NOT last_out MATCHES "= 0.433333 \\(the default agent sized for tiles\\)")
  message(FATAL_ERROR "inspect does not say the tile-sized default applied:\n${last_out}")
endif()
expect_success(inspect "${WORK_DIR}/office.nav" --json)
string(JSON office_agent ERROR_VARIABLE missing GET "${last_out}" alert agent_defaults)
string(JSON office_bake ERROR_VARIABLE missing_bake GET "${last_out}" bake agent_defaults)
if(NOT missing OR NOT missing_bake)
  message(FATAL_ERROR "the office (paper agent) records agent_defaults: ${office_agent} ${office_bake}")
endif()
expect_success(inspect "${WORK_DIR}/tile.nav" --json)
string(JSON tile_agent GET "${last_out}" alert agent_defaults)
if(NOT tile_agent STREQUAL "tile")
  message(FATAL_ERROR "inspect --json: alert.agent_defaults = ${tile_agent}, expected tile")
endif()

# The same defaults where a map file is read directly: render/path/export of the LDtk level.
expect_success(path "${PROJECT_FILE}" --ldtk-level Entrance --from 2.5,6.5 --to 17.5,2.5 --json)
string(JSON direct GET "${last_out}" status)
string(JSON direct_radius GET "${last_out}" alert robot_radius)
if(NOT direct STREQUAL "found" OR NOT direct_radius MATCHES "^0[.]3333333333333")
  message(FATAL_ERROR "path on the .ldtk: ${direct} with radius ${direct_radius}")
endif()

# Bad values, and a level the agent closes: the message names the radius, safety and where they came from.
expect_bad_input("--agent-size 'big' is not valid; expected auto (by kind of map), tile (sized for tiles) or paper"
                 bake "${PROJECT_FILE}" --ldtk-level Entrance -o "${WORK_DIR}/x.nav" --agent-size big)
expect_bad_input("--agent-size does not apply to the baked level" path "${WORK_DIR}/tile.nav" --from 2.5,6.5
                 --to 17.5,2.5 --agent-size tile)
# Cellar's cell farthest from a wall is 2 cells across and 1 down from a pillar: sqrt(5) = 2.23607.
expect_bad_input("robot radius 3 + safety distance 0.1 leaves no free cell on the map (its largest distance to an \
obstacle is 2.23607 world units); use a smaller radius or safety distance, or finer cells (radius given, safety tile"
                 bake "${PROJECT_FILE}" --ldtk-level Cellar -o "${WORK_DIR}/x.nav" --quiet --robot-radius 3)
expect_bad_input("(radius paper, safety given; the paper's agent (0.3 + 0.9) closes one-tile doors, --agent-size tile" bake "${PROJECT_FILE}" --ldtk-level Cellar
                 -o "${WORK_DIR}/x.nav" --quiet --agent-size paper --safety 2.5)
message(STATUS "agent defaults: tile-sized for LDtk and Tiled (doors open), paper for the office (its property) and \
MovingAI, given wins")

# The Tiled collision flags (--collision-layer, --collision-objects, --coverage) on the
# commands that read a map, on tests/data/tiled/shooter.tmj and .tmx (the same map). Truth:
# the map's shapes as tests/data/tiled/README.md describes them, and the two files agreeing.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")

set(JSON_MAP "${SOURCE_DIR}/tests/data/tiled/shooter.tmj")
set(TMX_MAP "${SOURCE_DIR}/tests/data/tiled/shooter.tmx")
set(WALLS --collision-layer Obstacles --collision-objects wall --collision-objects rock)

# Nothing marks collision: every command that reads the map says so, listing the layers.
foreach(map IN ITEMS "${JSON_MAP}" "${TMX_MAP}")
  expect_bad_input("tile layers 'Ground', 'Trees'; object layers 'Obstacles'" render "${map}" -o "${WORK_DIR}/x.png")
  expect_bad_input("--collision-layer NAME" bake "${map}" -o "${WORK_DIR}/x.nav" --quiet)
  expect_bad_input("nothing marks which cells are blocked" export "${map}" --layer grid -o -)
  expect_bad_input("nothing marks which cells are blocked" path "${map}" --from 2.5,5.5 --to 17.5,5.5)
  expect_bad_input("'Ground' (--collision-layer) block every cell (240 of 240" export "${map}" --layer grid -o -
                   --collision-layer Ground)
endforeach()

# The walls, cell by cell, in rows from the top (export writes the top row first).
function(export_rows map out_var)
  expect_success(export "${map}" --layer grid -o - ${ARGN})
  string(REPLACE "," "" text "${last_out}")
  string(REGEX REPLACE "\n$" "" text "${text}")
  string(REPLACE "\n" ";" rows "${text}")
  set(${out_var} "${rows}" PARENT_SCOPE)
endfunction()
export_rows("${JSON_MAP}" json_any ${WALLS})
export_rows("${TMX_MAP}" tmx_any ${WALLS})
export_rows("${JSON_MAP}" json_half ${WALLS} --coverage half)
export_rows("${TMX_MAP}" tmx_half ${WALLS} --coverage half)
if(NOT json_any STREQUAL tmx_any OR NOT json_half STREQUAL tmx_half)
  message(FATAL_ERROR "the .tmj and .tmx of one map import differently:\n${json_any}\n${tmx_any}")
endif()
list(GET json_any 0 top)
list(GET json_any 11 bottom)
list(GET json_any 2 row2)
list(GET json_any 5 row5)
list(GET json_any 7 row7)
list(GET json_half 5 row5_half)
list(GET json_half 7 row7_half)
list(GET json_any 8 row8)
# The ellipse (centre (13.75, 6.25) tiles, radius 1.25) covers, in columns 12, 13, 14, the
# shares 0.23, 0.94, 0.67 of row 5 and 0.03, 0.44, 0.23 of row 7: any overlap blocks all
# three in both rows, at least half blocks columns 13 and 14 of row 5 and nothing of row 7.
foreach(check IN ITEMS "top;11111111111111111111" "bottom;11111111111111111111" "row2;00000100000000000000"
                       "row5;00000000000011100000" "row5_half;00000000000001100000"
                       "row7;00000000000011100000" "row7_half;00000000000000000000"
                       "row8;00000000000000000000")
  list(GET check 0 name)
  list(GET check 1 expected)
  if(NOT "${${name}}" STREQUAL expected)
    message(FATAL_ERROR "${name}: ${${name}}, expected ${expected} (the zombie zone and player point stay free)")
  endif()
endforeach()

# Collision-editor shapes (tests/data/tiled/forest.tmj, make_forest.py): the fence's shapes
# are the top 6 px of its tiles, flipped vertically along the bottom, so rows 1 and 12 block
# from column 1 to 22; the hedge of column 11 leaves its gap at row 7; the Ground tiles
# (no shapes) block nothing, so rows 0 and 13 are free.
export_rows("${SOURCE_DIR}/tests/data/tiled/forest.tmj" forest)
list(GET forest 0 forest_top)
list(GET forest 1 forest_fence)
list(GET forest 12 forest_fence_flipped)
list(GET forest 7 forest_gap)
foreach(check IN ITEMS "forest_top;000000000000000000000000" "forest_fence;011111111111111111111110"
                       "forest_fence_flipped;011111111111111111111110" "forest_gap;010000000000000000000010")
  list(GET check 0 name)
  list(GET check 1 expected)
  if(NOT "${${name}}" STREQUAL expected)
    message(FATAL_ERROR "${name}: ${${name}}, expected ${expected} (collision-editor shapes)")
  endif()
endforeach()

# Bad values name the flag and the fix.
expect_bad_input("--coverage 'most' is not valid; expected any or half" export "${JSON_MAP}" --layer grid -o -
                 ${WALLS} --coverage most)
expect_bad_input("--collision-layer: 1 required TEXT missing" export "${JSON_MAP}" --layer grid -o - --collision-layer=)
expect_bad_input("--collision-objects 'Wall' matches no object of layer(s) 'Obstacles'" render "${JSON_MAP}"
                 -o "${WORK_DIR}/x.png" --collision-layer Obstacles --collision-objects Wall)
expect_bad_input("no tile or object layer named 'obstacles'" bake "${TMX_MAP}" -o "${WORK_DIR}/x.nav" --quiet
                 --collision-layer obstacles)
expect_bad_input("--collision-layer applies to Tiled maps" export "${SOURCE_DIR}/tests/data/movingai/rmtst01.map"
                 --layer grid -o - --collision-layer walls)
expect_bad_input("--coverage applies to Tiled maps" bake "${SOURCE_DIR}/tests/data/movingai/rmtst01.map"
                 -o "${WORK_DIR}/x.nav" --quiet --coverage half)

# Bake with the flags; the baked level refuses them (they were fixed at bake time).
expect_success(bake "${TMX_MAP}" -o "${WORK_DIR}/shooter.nav" --quiet ${WALLS} --robot-radius 0.3 --safety 0.1)
expect_success(path "${WORK_DIR}/shooter.nav" --from 2.5,5.5 --to 17.5,5.5)
expect_bad_input("--collision-layer does not apply to the baked level" path "${WORK_DIR}/shooter.nav"
                 --from 2.5,5.5 --to 17.5,5.5 --collision-layer Obstacles)
# Training on a map file takes the same flags; they make no sense for a random map.
expect_bad_input("nothing marks which cells are blocked" train --mdp oa --map "${JSON_MAP}" --samples 200
                 -o "${WORK_DIR}/p.json" --quiet)
expect_success(train --mdp oa --map "${TMX_MAP}" --samples 200 -o "${WORK_DIR}/p.json" --quiet ${WALLS})
expect_bad_input("--coverage applies to Tiled maps (.tmj, .json, .tmx) only; 'random' is not one" study
                 --trainings 1 --map random --coverage half --quiet)
message(STATUS "tiled flags: layers listed, walls as drawn in .tmj and .tmx, bad values named")

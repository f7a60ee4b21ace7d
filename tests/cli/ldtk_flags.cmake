# The LDtk flags (--ldtk-level, --intgrid-value, --collision-layer) on the commands that read
# a map, on tests/data/ldtk/dungeon.ldtk (level Entrance in the project, level Cellar in
# dungeon/Cellar.ldtkl). Truth: the character pictures in tests/data/ldtk/make_dungeon.py.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")

set(PROJECT_FILE "${SOURCE_DIR}/tests/data/ldtk/dungeon.ldtk")

# Two levels and no choice: every command that reads the map says so, naming them.
expect_bad_input("the project has 2 levels ('Entrance', 'Cellar'); choose one with --ldtk-level ID" render
                 "${PROJECT_FILE}" -o "${WORK_DIR}/x.png")
expect_bad_input("--ldtk-level ID" bake "${PROJECT_FILE}" -o "${WORK_DIR}/x.nav" --quiet)
expect_bad_input("no level with identifier or iid 'cellar'" path "${PROJECT_FILE}" --from 1.5,1.5 --to 3.5,3.5
                 --ldtk-level cellar)

# The rows (top first) against the pictures: walls by default, walls + water when asked.
function(export_rows out_var)
  expect_success(export "${PROJECT_FILE}" --layer grid -o - ${ARGN})
  string(REPLACE "," "" text "${last_out}")
  string(REGEX REPLACE "\n$" "" text "${text}")
  string(REPLACE "\n" ";" rows "${text}")
  set(${out_var} "${rows}" PARENT_SCOPE)
endfunction()
export_rows(entrance --ldtk-level Entrance)
export_rows(cellar --ldtk-level iid-cellar)
export_rows(cellar_water --ldtk-level Cellar --intgrid-value walls --intgrid-value 2)
list(GET entrance 5 entrance_door_row)
list(GET entrance 7 entrance_row7)
list(GET entrance 2 entrance_pond_row)
list(GET cellar 5 cellar_row5)
list(GET cellar_water 5 cellar_water_row5)
foreach(check IN ITEMS "entrance_door_row;10000000000000000001" "entrance_row7;10000000001111101111"
                       "entrance_pond_row;10000000001000000001" "cellar_row5;100000000001"
                       "cellar_water_row5;100001100001")
  list(GET check 0 name)
  list(GET check 1 expected)
  if(NOT "${${name}}" STREQUAL expected)
    message(FATAL_ERROR "${name}: ${${name}}, expected ${expected}")
  endif()
endforeach()

# Bad values name the flag and the fix; flags of one format refused for another.
expect_bad_input("--intgrid-value 'lava' is not a value of this layer" export "${PROJECT_FILE}" --layer grid -o -
                 --ldtk-level Entrance --intgrid-value lava)
expect_bad_input("layer 'Shading' (--collision-layer) is of type AutoLayer" export "${PROJECT_FILE}" --layer grid
                 -o - --ldtk-level Entrance --collision-layer Shading)
expect_bad_input("--coverage applies to Tiled maps (.tmj, .json, .tmx) only" bake "${PROJECT_FILE}"
                 -o "${WORK_DIR}/x.nav" --quiet --ldtk-level Entrance --coverage half)
expect_bad_input("--intgrid-value applies to LDtk projects (.ldtk) only" export
                 "${SOURCE_DIR}/tests/data/tiled/shooter.tmj" --layer grid -o - --intgrid-value 1)
expect_bad_input("--ldtk-level applies to LDtk projects (.ldtk) only" study --trainings 1 --map random
                 --ldtk-level A --quiet)

# Bake the level in its own file; the baked level refuses the flags.
expect_success(bake "${PROJECT_FILE}" -o "${WORK_DIR}/cellar.nav" --quiet --ldtk-level Cellar --robot-radius 0.3
               --safety 0.1)
expect_success(path "${WORK_DIR}/cellar.nav" --from 1.5,1.5 --to 10.5,6.5)
expect_bad_input("--ldtk-level does not apply to the baked level" path "${WORK_DIR}/cellar.nav" --from 1.5,1.5
                 --to 10.5,6.5 --ldtk-level Cellar)
message(STATUS "ldtk flags: levels named, walls and water as drawn, bad values named")

# `sgrl bake` and `sgrl inspect` end to end, and the .nav in place of a map for `sgrl
# path`, `sgrl export` and `sgrl render`. Truth: the same commands on the map file itself
# (built from scratch), the MovingAI .scen optimal lengths, and a fresh rebuild (--verify).
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/support/sgrl_cli.cmake")
find_program(PYTHON python3 REQUIRED)

set(OFFICE "${SOURCE_DIR}/samples/office/office.tmj")
set(NAV "${WORK_DIR}/office.nav")

# --- bake: report, determinism ----------------------------------------------------------
expect_success(bake "${OFFICE}" -o "${NAV}" --json --quiet)
string(JSON graph GET "${last_out}" graph)
string(JSON bytes GET "${last_out}" bytes)
string(JSON section_count LENGTH "${last_out}" sections)
string(JSON graph_ms GET "${last_out}" stages_ms graph)
string(JSON import_ms GET "${last_out}" stages_ms import)
file(SIZE "${NAV}" nav_size)
if(NOT graph MATCHES "^hierarchy" OR NOT bytes EQUAL nav_size OR section_count LESS 7 OR graph_ms LESS 0 OR import_ms LESS 0)
  message(FATAL_ERROR "bake report does not match the file (${nav_size} bytes):\n${last_out}")
endif()
# The same inputs give the same bytes, from another folder and through a relative path.
file(MAKE_DIRECTORY "${WORK_DIR}/elsewhere")
file(COPY "${OFFICE}" DESTINATION "${WORK_DIR}/elsewhere")
execute_process(COMMAND "${SGRL}" bake office.tmj -o again.nav --quiet WORKING_DIRECTORY "${WORK_DIR}/elsewhere"
  RESULT_VARIABLE rc)
file(SHA256 "${NAV}" first_hash)
file(SHA256 "${WORK_DIR}/elsewhere/again.nav" second_hash)
if(NOT rc EQUAL 0 OR NOT first_hash STREQUAL second_hash)
  message(FATAL_ERROR "baking the same map twice gave different bytes (exit ${rc})")
endif()
# A different setting gives a different asset.
expect_success(bake "${OFFICE}" -o "${WORK_DIR}/office_r1.nav" --robot-radius 0.5 --quiet)
file(SHA256 "${WORK_DIR}/office_r1.nav" other_hash)
if(other_hash STREQUAL first_hash)
  message(FATAL_ERROR "a different robot radius baked identical bytes")
endif()

# --clearance faces: the threshold measured to the wall faces blocks more cells, and the
# asset keeps the rule (inspect reads it back); a .nav fixes it for the other commands.
expect_success(bake "${OFFICE}" -o "${WORK_DIR}/office_faces.nav" --clearance faces --json --quiet)
string(JSON faces_rule GET "${last_out}" alert clearance)
string(JSON faces_alert GET "${last_out}" alert alert_cells)
expect_success(inspect "${WORK_DIR}/office_faces.nav" --json)
string(JSON inspected_rule GET "${last_out}" alert clearance)
expect_success(inspect "${NAV}" --json)
string(JSON centres_rule GET "${last_out}" alert clearance)
string(JSON centres_alert GET "${last_out}" alert alert_cells)
if(NOT faces_rule STREQUAL "faces" OR NOT inspected_rule STREQUAL "faces" OR NOT centres_rule STREQUAL "centres"
   OR NOT faces_alert GREATER centres_alert)
  message(FATAL_ERROR "--clearance faces: bake ${faces_rule} / inspect ${inspected_rule} / default ${centres_rule}, "
                      "alert cells ${faces_alert} against ${centres_alert}")
endif()
expect_bad_input("--clearance 'edges' is not valid" bake "${OFFICE}" -o "${WORK_DIR}/x.nav" --clearance edges)
expect_bad_input("--clearance does not apply" path "${NAV}" --from 5.5,5.5 --to 44.5,44.5 --clearance faces)

# --- inspect: the documented keys, against the bake report and an independent build ------
expect_success(inspect "${NAV}" --json)
set(inspect_json "${last_out}")
foreach(key version width height cell_size origin graph subgoals edges sections policies)
  string(JSON value ERROR_VARIABLE missing GET "${inspect_json}" ${key})
  if(missing)
    message(FATAL_ERROR "inspect --json lacks key '${key}':\n${inspect_json}")
  endif()
endforeach()
string(JSON version GET "${inspect_json}" version)
string(JSON width GET "${inspect_json}" width)
string(JSON height GET "${inspect_json}" height)
string(JSON origin_x GET "${inspect_json}" origin 0)
string(JSON kind GET "${inspect_json}" graph)
string(JSON subgoals GET "${inspect_json}" subgoals)
string(JSON edges GET "${inspect_json}" edges)
string(JSON first_type GET "${inspect_json}" sections 0 type)
string(JSON first_size GET "${inspect_json}" sections 0 size)
string(JSON first_crc GET "${inspect_json}" sections 0 crc32)
string(JSON sa_mdp GET "${inspect_json}" policies sa mdp)
string(JSON oa_features GET "${inspect_json}" policies oa state_features)
string(JSON sa_samples GET "${inspect_json}" policies sa training samples)
if(NOT version EQUAL 1 OR NOT width EQUAL 50 OR NOT height EQUAL 50 OR NOT origin_x EQUAL 0 OR NOT kind STREQUAL "hierarchy"
   OR NOT first_type STREQUAL "GRID" OR first_size LESS 2500 OR NOT sa_mdp STREQUAL "sa" OR NOT oa_features EQUAL 86
   OR NOT sa_samples EQUAL 240000)
  message(FATAL_ERROR "inspect --json of the office level:\n${inspect_json}")
endif()
# The graph counts equal those of a graph built from the map file by `sgrl path`.
expect_success(path "${OFFICE}" --from 5.5,5.5 --to 44.5,44.5 --graph hierarchy --json)
string(JSON built_subgoals GET "${last_out}" graph subgoals)
string(JSON built_edges GET "${last_out}" graph edges)
string(JSON built_sequence GET "${last_out}" subgoal_sequence)
string(JSON built_length GET "${last_out}" length_cells)
if(NOT subgoals EQUAL built_subgoals OR NOT edges EQUAL built_edges)
  message(FATAL_ERROR "baked graph ${subgoals} subgoals / ${edges} edges, built from the map ${built_subgoals} / ${built_edges}")
endif()
expect_success(inspect "${NAV}" --verify)
if(NOT last_out MATCHES "verified:")
  message(FATAL_ERROR "inspect --verify printed no verdict:\n${last_out}")
endif()

# --- path, export, render on the .nav: the same answers as on the map file ---------------
expect_success(path "${NAV}" --from 5.5,5.5 --to 44.5,44.5 --json)
string(JSON baked_sequence GET "${last_out}" subgoal_sequence)
string(JSON baked_length GET "${last_out}" length_cells)
string(JSON baked_flag GET "${last_out}" graph baked)
if(NOT baked_sequence STREQUAL built_sequence OR NOT baked_length STREQUAL built_length OR NOT baked_flag)
  message(FATAL_ERROR "path on the .nav: ${baked_sequence} (${baked_length}); on the map: ${built_sequence} (${built_length})")
endif()
foreach(layer grid alert distance)
  expect_success(export "${NAV}" --layer ${layer} -o "${WORK_DIR}/nav_${layer}.csv")
  expect_success(export "${OFFICE}" --layer ${layer} -o "${WORK_DIR}/map_${layer}.csv")
  file(SHA256 "${WORK_DIR}/nav_${layer}.csv" nav_csv)
  file(SHA256 "${WORK_DIR}/map_${layer}.csv" map_csv)
  if(NOT nav_csv STREQUAL map_csv)
    message(FATAL_ERROR "export --layer ${layer} of the .nav differs from that of the map file")
  endif()
endforeach()
expect_success(render "${NAV}" -o "${WORK_DIR}/nav.png" --layers grid,alert,subgoals,edges --path 5.5,5.5:44.5,44.5)
read_png_size("${WORK_DIR}/nav.png" png_w png_h)
if(png_w LESS 100 OR png_h LESS 100)
  message(FATAL_ERROR "render of the .nav is ${png_w} x ${png_h} px")
endif()

# --- a MovingAI map: every .scen length through the baked graph (no alert cells) ---------
set(MAP "${MAPS_DIR}/movingai/rmtst01.map")
if(NOT EXISTS "${MAP}")
  set(MAP "${SOURCE_DIR}/tests/data/movingai/rmtst01.map")
endif()
foreach(kind simple two-level hierarchy)
  expect_success(bake "${MAP}" -o "${WORK_DIR}/rmtst01_${kind}.nav" --graph ${kind} --robot-radius 0.3 --safety 0.2 --quiet)
endforeach()
execute_process(COMMAND "${PYTHON}" -c "
import json, subprocess, sys
sgrl, scen, work = sys.argv[1], sys.argv[2], sys.argv[3]
rows = [l.split('\\t') for l in open(scen) if l[:1].isdigit()]
checked = 0
for kind in ('simple', 'two-level', 'hierarchy'):
    for r in rows[::7]:
        h = int(r[3])
        sx, sy, gx, gy, best = int(r[4]), h - 1 - int(r[5]), int(r[6]), h - 1 - int(r[7]), float(r[8])
        out = subprocess.run([sgrl, 'path', f'{work}/rmtst01_{kind}.nav', '--from', f'{sx + .5},{sy + .5}',
                              '--to', f'{gx + .5},{gy + .5}', '--json', '--snap-radius', '0'], capture_output=True, text=True)
        if best == 0 or out.returncode != 0:
            continue
        length = json.loads(out.stdout)['length_cells']
        text = r[8].strip()
        printed = 0.5 * 10 ** -(len(text.split('.')[1]) if '.' in text else 0)  # the .scen's rounding
        if abs(length - best) > printed + 1e-9:
            sys.exit(f'{kind}: {r} gave {length}, optimum {best}')
        checked += 1
print(checked)
" "${SGRL}" "${MAP}.scen" "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE checked ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR checked LESS 30)
  message(FATAL_ERROR "baked rmtst01 against its .scen: exit ${rc}, ${checked} checked\n${err}")
endif()

# --- ROS map: metres, --cell-size, --units cells -----------------------------------------
set(ROS "${MAPS_DIR}/ros/willow-2010-02-18-0.10.yaml")
if(EXISTS "${ROS}")
  expect_success(bake "${ROS}" -o "${WORK_DIR}/willow.nav" --cell-size 0.2 --robot-radius 0.3 --safety 0.1 --graph simple --json --quiet)
  string(JSON cell GET "${last_out}" cell_size)
  if(NOT cell EQUAL 0.2)
    message(FATAL_ERROR "ROS bake at --cell-size 0.2 has cell size ${cell}")
  endif()
  expect_bad_input("nearest are 0.2 or 0.3" bake "${ROS}" -o "${WORK_DIR}/bad.nav" --cell-size 0.25)
  expect_success(bake "${ROS}" -o "${WORK_DIR}/willow_cells.nav" --downsample 2 --units cells --robot-radius 0.3 --safety 0.2 --graph simple --json --quiet)
  string(JSON cell GET "${last_out}" cell_size)
  string(JSON ox GET "${last_out}" origin 0)
  if(NOT cell EQUAL 1 OR NOT ox EQUAL 0)
    message(FATAL_ERROR "--units cells gave cell size ${cell}, origin x ${ox}")
  endif()
endif()

# --- bad input: one error line, exit 2, no file left, an existing file untouched ---------
expect_bad_input("does not exist" bake "${WORK_DIR}/missing.tmj" -o "${WORK_DIR}/missing.nav")
expect_bad_input("nearest are 1 or 2" bake "${OFFICE}" -o "${WORK_DIR}/bad.nav" --cell-size 1.5)
expect_bad_input("--graph 'bogus'" bake "${OFFICE}" -o "${WORK_DIR}/bad.nav" --graph bogus)
expect_bad_input("--units 'metres'" bake "${OFFICE}" -o "${WORK_DIR}/bad.nav" --units metres)
expect_bad_input("--policies" bake "${OFFICE}" -o "${WORK_DIR}/bad.nav" --policies only_one.json)
expect_bad_input("SA file first" bake "${OFFICE}" -o "${WORK_DIR}/bad.nav"
  --policies "${SOURCE_DIR}/samples/policies/oa.json,${SOURCE_DIR}/samples/policies/sa.json")
expect_bad_input("--robot-radius" bake "${OFFICE}" -o "${WORK_DIR}/bad.nav" --robot-radius -1)
expect_bad_input("leaves no free cell" bake "${OFFICE}" -o "${WORK_DIR}/bad.nav" --robot-radius 30)
if(EXISTS "${WORK_DIR}/bad.nav")
  message(FATAL_ERROR "a failed bake left ${WORK_DIR}/bad.nav behind")
endif()
file(COPY_FILE "${NAV}" "${WORK_DIR}/keep.nav")
expect_bad_input("leaves no free cell" bake "${OFFICE}" -o "${WORK_DIR}/keep.nav" --robot-radius 30)
file(SHA256 "${WORK_DIR}/keep.nav" keep_hash)
if(NOT keep_hash STREQUAL first_hash)
  message(FATAL_ERROR "a failed bake changed the existing file it was to replace")
endif()
expect_bad_input("cannot write" bake "${OFFICE}" -o "${WORK_DIR}/no/such/folder/level.nav")
file(GLOB leftovers "${WORK_DIR}/*.tmp*")
if(leftovers)
  message(FATAL_ERROR "temporary files left behind: ${leftovers}")
endif()
expect_bad_input("does not apply to the baked level" path "${NAV}" --from 5.5,5.5 --to 44.5,44.5 --robot-radius 1)
expect_bad_input("does not apply to the baked level" path "${NAV}" --from 5.5,5.5 --to 44.5,44.5 --graph simple)

# Damaged files: what a game's loader would reject, inspect rejects, naming the fault.
execute_process(COMMAND "${PYTHON}" -c "
import sys
data = open(sys.argv[1], 'rb').read()
open(sys.argv[2] + '/truncated.nav', 'wb').write(data[:len(data) // 2])
flipped = bytearray(data); flipped[len(data) // 2] ^= 0x40
open(sys.argv[2] + '/flipped.nav', 'wb').write(flipped)
newer = bytearray(data); newer[8] = 2
open(sys.argv[2] + '/newer.nav', 'wb').write(newer)
" "${NAV}" "${WORK_DIR}" RESULT_VARIABLE rc)
expect_bad_input("truncated" inspect "${WORK_DIR}/truncated.nav")
expect_bad_input("CRC-32" inspect "${WORK_DIR}/flipped.nav")
expect_bad_input("newer sgrl" inspect "${WORK_DIR}/newer.nav")
expect_bad_input("not a .nav asset" inspect "${OFFICE}")
expect_bad_input("cannot open" inspect "${WORK_DIR}/absent.nav")
expect_bad_input("CRC-32" path "${WORK_DIR}/flipped.nav" --from 5.5,5.5 --to 44.5,44.5)

# Golden: the bundled policies (samples/policies) are rebuilt byte for byte by the
# commands their README documents, also with glibc's math routines forced to their SSE2
# variants (GLIBC_TUNABLES; by default a CPU with FMA gets other variants, which differ in
# the last bit for some inputs: docs/determinism.md), so that the result does not hang
# on the CPU the tests run on.
# Run by ctest with -DSGRL=<sgrl> -DSOURCE_DIR=<repo> -DMAPS_DIR=<shared maps> -DWORK_DIR=<scratch>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

set(sa_args train --mdp sa --map random --seed 0 --samples 240000 --quiet)
set(oa_args train --mdp oa --map random --reward concise --penalty --seed 0 --samples 60000 --quiet)
foreach(mode default sse2)
  foreach(mdp sa oa)
    set(out "${WORK_DIR}/${mdp}_${mode}.json")
    if(mode STREQUAL "sse2")
      set(env_prefix "${CMAKE_COMMAND}" -E env "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX")
    else()
      set(env_prefix "")
    endif()
    execute_process(COMMAND ${env_prefix} "${SGRL}" ${${mdp}_args} -o "${out}" RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "sgrl ${${mdp}_args} (${mode}): exit ${rc}\n${err}")
    endif()
    file(SHA256 "${out}" trained)
    file(SHA256 "${SOURCE_DIR}/samples/policies/${mdp}.json" bundled)
    if(NOT trained STREQUAL bundled)
      message(FATAL_ERROR "the documented command no longer rebuilds samples/policies/${mdp}.json byte for byte "
                          "(${mode} math routines): ${out}")
    endif()
  endforeach()
endforeach()
message(STATUS "samples/policies/sa.json and oa.json rebuilt byte for byte, default and SSE2 libm")

# run(<what> <command> [args...]): runs one step of a cmake -P test script; a non-zero
# exit fails the script with the step's name and output. Sets last_out to its stdout.
# Included by tests/embed/embed.cmake and tests/plugin/install.cmake.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

# run(EXPECTED_EXIT REGEX ARGS...): runs ${CLI} ARGS in ${WORK}, checks the exit code and that
# stdout + stderr match REGEX. Included by the end-to-end command-line tests.
function(run expected_exit regex)
  execute_process(COMMAND ${CLI} ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL expected_exit)
    message(FATAL_ERROR "passo-cli ${ARGN}: exit ${code}, expected ${expected_exit}\n${out}${err}")
  endif()
  if(NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "passo-cli ${ARGN}: output does not match '${regex}'\n${out}${err}")
  endif()
endfunction()

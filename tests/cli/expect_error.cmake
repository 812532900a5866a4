# expect_error(WHAT PATTERN ARGS...): runs `${LIKENESS} -q ARGS...` and fails the test unless it exits with
# status 1 and prints exactly one line on stderr matching PATTERN (the CLI's one-line errors).
function(expect_error what pattern)
  execute_process(COMMAND ${LIKENESS} -q ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX MATCHALL "\n" lines "${err}")
  list(LENGTH lines n)
  if(NOT rc EQUAL 1 OR NOT n EQUAL 1 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: exit ${rc}, stderr '${err}'")
  endif()
endfunction()

# Reports test cases left out for want of the development data (a CTest test that runs nothing; its output
# matches the test's SKIP_REGULAR_EXPRESSION). -DWHAT=<what>, -DDATA=<folder>, -DSUITE=<Catch2 executable> (optional:
# its [shared] cases are listed by name).
set(names "")
if(SUITE)
  execute_process(COMMAND ${SUITE} --list-test-names-only "[shared]" OUTPUT_VARIABLE names OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
if(names)
  string(REPLACE "\n" ";" list "${names}")
  list(LENGTH list count)
  string(REPLACE "\n" "\n  - " names "\n${names}")
  set(cases "cases")
  if(count EQUAL 1)
    set(cases "case")
  endif()
  message("left out for want of ${DATA} (the development data): ${WHAT}, ${count} ${cases}:${names}")
else()
  message("left out for want of ${DATA} (the development data): ${WHAT}")
endif()

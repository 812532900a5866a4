# The CLI as a user runs it.
if(LIKENESS_CLI)
  add_test(NAME likeness_cli_version COMMAND likeness --version)
  set_tests_properties(likeness_cli_version PROPERTIES PASS_REGULAR_EXPRESSION "likeness ${PROJECT_VERSION}" LABELS cli)
  add_test(NAME likeness_cli_demo COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/demo -P ${CMAKE_CURRENT_SOURCE_DIR}/run_demo.cmake)
  set_tests_properties(likeness_cli_demo PROPERTIES LABELS cli)
  add_test(NAME likeness_cli_bad_argument COMMAND likeness demo --samples 2)
  set_tests_properties(likeness_cli_bad_argument PROPERTIES WILL_FAIL TRUE LABELS cli)
endif()

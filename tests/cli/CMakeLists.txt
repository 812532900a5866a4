# The CLI as a user runs it.
if(LIKENESS_CLI)
  add_test(NAME likeness_cli_version COMMAND likeness --version)
  set_tests_properties(likeness_cli_version PROPERTIES PASS_REGULAR_EXPRESSION "likeness ${PROJECT_VERSION}" LABELS cli)
  add_test(NAME likeness_cli_demo COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/demo -P ${CMAKE_CURRENT_SOURCE_DIR}/run_demo.cmake)
  set_tests_properties(likeness_cli_demo PROPERTIES LABELS cli)
  add_test(NAME likeness_cli_bad_argument COMMAND likeness demo --samples 2)
  set_tests_properties(likeness_cli_bad_argument PROPERTIES WILL_FAIL TRUE LABELS cli)
  # CT import on the small headsq volume, read in place from ../shared/data.
  add_test(NAME likeness_cli_segment COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DCT=${PROJECT_SOURCE_DIR}/../shared/data/headsq/quarter.nhdr -DOUT=${CMAKE_CURRENT_BINARY_DIR}/segment
           -P ${CMAKE_CURRENT_SOURCE_DIR}/run_segment.cmake)
  set_tests_properties(likeness_cli_segment PROPERTIES LABELS cli SKIP_REGULAR_EXPRESSION "shared data not found")
  add_test(NAME likeness_cli_segment_missing_file COMMAND likeness segment --ct /nonexistent/ct.nhdr --bone 300 --skull x.ply)
  set_tests_properties(likeness_cli_segment_missing_file PROPERTIES WILL_FAIL TRUE LABELS cli)
endif()
if(LIKENESS_CLI)
  # Evaluation on two concentric cubes written by the script, and its one-line errors.
  add_test(NAME likeness_cli_eval COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/eval -P ${CMAKE_CURRENT_SOURCE_DIR}/run_eval.cmake)
  set_tests_properties(likeness_cli_eval PROPERTIES LABELS cli)
endif()

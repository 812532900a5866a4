likeness_add_test_suite(likeness_document_tests
  SOURCES
    case_report_test.cpp
    command_property_test.cpp
    command_test.cpp
    growth_test.cpp
    project_file_test.cpp
    sample_document_test.cpp
    sculpt_test.cpp
  LIBS likeness::document
  LABELS document)
# The sample-document tests are skipped when the sample case is missing.
set_property(TEST likeness_document_tests APPEND PROPERTY ENVIRONMENT "LIKENESS_SAMPLE_DIR=${LIKENESS_SAMPLE_DIR}")


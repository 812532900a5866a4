likeness_add_test_suite(likeness_core_tests
  SOURCES atomic_file_test.cpp base64_test.cpp output_set_test.cpp json_file_test.cpp sha256_test.cpp similarity_fit_test.cpp text_lines_test.cpp
  LIBS likeness::core
  LABELS core)

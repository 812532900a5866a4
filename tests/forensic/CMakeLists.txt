likeness_add_test_suite(likeness_test_forensic
  SOURCES
    landmark_catalogue_test.cpp
    tissue_depth_table_test.cpp
    depth_lookup_test.cpp
  LIBS likeness::forensic
  LABELS forensic)

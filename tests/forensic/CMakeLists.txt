likeness_add_test_suite(likeness_test_forensic
  SOURCES
    depth_lookup_test.cpp
    dowel_file_test.cpp
    dowel_placement_test.cpp
    extra_dowels_test.cpp
    landmark_catalogue_test.cpp
    landmark_network_test.cpp
    reconstructor_test.cpp
    similarity_fit_test.cpp
    tissue_depth_table_test.cpp
  LIBS likeness::forensic
  LABELS forensic)

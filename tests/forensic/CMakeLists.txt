likeness_add_test_suite(likeness_test_forensic
  SOURCES
    distance_statistics_test.cpp
    surface_distance_test.cpp
    evaluation_test.cpp
    face_region_test.cpp
    heatmap_test.cpp
    naive_offset_test.cpp
  LIBS likeness::forensic
  LABELS forensic)

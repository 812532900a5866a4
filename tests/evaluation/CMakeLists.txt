likeness_add_test_suite(likeness_evaluation_tests SHARED
  SOURCES
    distance_statistics_test.cpp
    evaluation_test.cpp
    face_measures_test.cpp
    face_region_test.cpp
    heatmap_test.cpp
    naive_offset_test.cpp
    outer_surface_test.cpp
    surface_distance_test.cpp
  LIBS likeness::evaluation likeness::forensic likeness::spline likeness::volume
  LABELS evaluation)
target_compile_definitions(likeness_evaluation_tests PRIVATE LIKENESS_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

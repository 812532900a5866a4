likeness_add_test_suite(likeness_growth_tests SHARED
  SOURCES
    growth_landmark_test.cpp
    growth_model_test.cpp
    automatic_weights_test.cpp
    growth_files_test.cpp
    atlas_targets_test.cpp
    interpenetration_test.cpp
    weight_brush_test.cpp
    weight_transfer_test.cpp
    growth_heads_test.cpp
  LIBS likeness::growth
  LABELS growth)
target_compile_definitions(likeness_growth_tests PRIVATE LIKENESS_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

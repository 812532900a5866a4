likeness_add_test_suite(likeness_forensic_tests SHARED
  SOURCES
    anatomical_frame_test.cpp
    depth_lookup_test.cpp
    dowel_file_test.cpp
    dowel_placement_test.cpp
    frankfurt_horizontal_test.cpp
    landmark_catalogue_test.cpp
    landmark_network_test.cpp
    reference_network_test.cpp
    rhine_placement_test.cpp
    skull_projection_test.cpp
    skull_symmetry_test.cpp
    tissue_depth_table_test.cpp
  LIBS likeness::forensic likeness::evaluation likeness::spline likeness::volume
  LABELS forensic)
target_compile_definitions(likeness_forensic_tests PRIVATE LIKENESS_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# The CGAL sample skull segmented by `likeness segment --ct skull_2.9.inr --bone 2.9`, for the Rhine placement test.
set(LIKENESS_CGAL_SKULL_MESH "" CACHE FILEPATH "Skull mesh segmented from CGAL's skull_2.9.inr, for the Rhine placement test")
if(LIKENESS_CGAL_SKULL_MESH)
  set_property(TEST likeness_forensic_tests APPEND PROPERTY ENVIRONMENT "LIKENESS_CGAL_SKULL_MESH=${LIKENESS_CGAL_SKULL_MESH}")
endif()

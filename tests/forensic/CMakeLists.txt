likeness_add_test_suite(likeness_forensic_tests
  SOURCES
    anatomical_frame_test.cpp
    cgal_template_test.cpp
    cylinder_method_test.cpp
    depth_lookup_test.cpp
    distance_statistics_test.cpp
    dowel_file_test.cpp
    dowel_placement_test.cpp
    evaluation_test.cpp
    extra_dowels_test.cpp
    face_measures_test.cpp
    face_region_test.cpp
    frankfurt_horizontal_test.cpp
    head_mesh_fit_test.cpp
    heatmap_test.cpp
    inverse_square_interpolation_test.cpp
    landmark_catalogue_test.cpp
    landmark_network_test.cpp
    naive_offset_test.cpp
    outer_surface_test.cpp
    reconstructor_test.cpp
    reference_network_test.cpp
    vault_dowels_test.cpp
    rhine_placement_test.cpp
    skull_projection_test.cpp
    skull_symmetry_test.cpp
    surface_distance_test.cpp
    template_free_test.cpp
    template_head_test.cpp
    tissue_depth_table_test.cpp
  LIBS likeness::forensic likeness::volume
  LABELS forensic)
target_compile_definitions(likeness_forensic_tests PRIVATE LIKENESS_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# The CGAL sample head (Debian libcgal-demo: data/meshes/head.off) for the default-template test.
set(LIKENESS_CGAL_HEAD "" CACHE FILEPATH "CGAL's data/meshes/head.off, for the default template test")
if(LIKENESS_CGAL_HEAD)
  set_property(TEST likeness_forensic_tests APPEND PROPERTY ENVIRONMENT "LIKENESS_CGAL_HEAD=${LIKENESS_CGAL_HEAD}")
endif()
# The CGAL sample skull segmented by `likeness segment --ct skull_2.9.inr --bone 2.9`, for the Rhine placement test.
set(LIKENESS_CGAL_SKULL_MESH "" CACHE FILEPATH "Skull mesh segmented from CGAL's skull_2.9.inr, for the Rhine placement test")
if(LIKENESS_CGAL_SKULL_MESH)
  set_property(TEST likeness_forensic_tests APPEND PROPERTY ENVIRONMENT "LIKENESS_CGAL_SKULL_MESH=${LIKENESS_CGAL_SKULL_MESH}")
endif()

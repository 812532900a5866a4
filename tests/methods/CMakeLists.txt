likeness_add_test_suite(likeness_methods_tests SHARED
  SOURCES
    cgal_template_test.cpp
    cylinder_method_test.cpp
    extra_dowels_test.cpp
    head_mesh_fit_test.cpp
    head_modes_test.cpp
    statistical_prior_test.cpp
    inverse_square_interpolation_test.cpp
    network_subdivision_test.cpp
    reconstructor_test.cpp
    template_free_test.cpp
    template_head_test.cpp
    vault_dowels_test.cpp
  LIBS likeness::methods likeness::evaluation likeness::volume
  LABELS methods)
target_compile_definitions(likeness_methods_tests PRIVATE LIKENESS_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# The CGAL sample head (Debian libcgal-demo: data/meshes/head.off) for the default-template test.
set(LIKENESS_CGAL_HEAD "" CACHE FILEPATH "CGAL's data/meshes/head.off, for the default template test")
if(LIKENESS_CGAL_HEAD)
  set_property(TEST likeness_methods_tests APPEND PROPERTY ENVIRONMENT "LIKENESS_CGAL_HEAD=${LIKENESS_CGAL_HEAD}")
endif()

likeness_add_test_suite(likeness_spline_tests
  SOURCES cubic_basis_test.cpp tensor_surface_test.cpp hierarchical_surface_test.cpp tessellate_test.cpp surface_json_test.cpp closest_parameter_test.cpp control_net_test.cpp
  LIBS likeness::spline
  LABELS spline)

likeness_add_test_suite(likeness_fitting_tests
  SOURCES scattered_fit_test.cpp least_norm_test.cpp surface_fitter_test.cpp acceleration_test.cpp
  LIBS likeness::fitting
  LABELS fitting)
target_include_directories(likeness_fitting_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../spline)

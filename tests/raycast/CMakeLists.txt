likeness_add_test_suite(likeness_raycast_tests
  SOURCES ray_scene_test.cpp triangle_queries_test.cpp
  LIBS likeness::raycast
  LABELS raycast)

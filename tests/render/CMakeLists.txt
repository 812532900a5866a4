# The renderer on an EGL off-screen context (Mesa's llvmpipe): needs neither a GPU nor an X server.
# LIKENESS_RENDER_TEST_OUT=<folder> makes the tests also write their images there, to look at.
likeness_add_test_suite(likeness_render_tests
  SOURCES camera_test.cpp dowel_glyphs_test.cpp scene_renderer_test.cpp cgal_skull_render_test.cpp
  LIBS likeness::render likeness::raycast likeness::spline
  LABELS render)
if(LIKENESS_CGAL_SKULL_MESH)
  set_property(TEST likeness_render_tests APPEND PROPERTY ENVIRONMENT "LIKENESS_CGAL_SKULL_MESH=${LIKENESS_CGAL_SKULL_MESH}")
endif()

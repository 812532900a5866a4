likeness_add_test_suite(likeness_mesh_tests
  SOURCES mesh_writer_test.cpp
  LIBS likeness::mesh
  LABELS mesh)

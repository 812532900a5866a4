likeness_add_test_suite(likeness_mesh_tests SHARED
  SOURCES
    mesh_writer_test.cpp
    obj_reader_test.cpp
    stl_reader_test.cpp
    ply_reader_test.cpp
    ply_colors_test.cpp
    off_reader_test.cpp
    gltf_writer_test.cpp
    mesh_reader_test.cpp
    skull_scale_test.cpp
    broken_files_test.cpp
    shared_data_test.cpp
    weld_vertices_test.cpp
    connected_components_test.cpp
    vertex_normals_test.cpp
    taubin_smooth_test.cpp
    vertex_adjacency_test.cpp
    decimate_test.cpp
    triangulate_polygon_test.cpp
    polygon_faces_test.cpp
    gltf_reader_test.cpp
    mesh_topology_test.cpp
  LIBS likeness::mesh
  LABELS mesh)


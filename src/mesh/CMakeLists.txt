add_library(likeness_mesh
  triangle_mesh.cpp
  mesh_topology.cpp
  reader_support.cpp
  triangulate_polygon.cpp
  polygon_list.cpp
  obj_reader.cpp
  stl_reader.cpp
  ply_reader.cpp
  off_reader.cpp
  gltf_reader.cpp
  mesh_reader.cpp
  skull_scale.cpp
  ply_writer.cpp
  obj_writer.cpp
  stl_writer.cpp
  off_writer.cpp
  gltf_writer.cpp
  mesh_writer.cpp
  weld_vertices.cpp
  remove_degenerate_faces.cpp
  remove_duplicate_faces.cpp
  remove_unreferenced_vertices.cpp
  connected_components.cpp
  vertex_normals.cpp
  vertex_adjacency.cpp
  taubin_smooth.cpp
  decimate.cpp
)
add_library(likeness::mesh ALIAS likeness_mesh)
likeness_module(likeness_mesh mesh)
target_link_libraries(likeness_mesh
  PUBLIC likeness::core
  PRIVATE TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer)

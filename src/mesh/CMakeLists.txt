add_library(likeness_mesh
  triangle_mesh.cpp
  mesh_topology.cpp
  ply_writer.cpp
  obj_writer.cpp
  mesh_writer.cpp
)
add_library(likeness::mesh ALIAS likeness_mesh)
target_link_libraries(likeness_mesh PUBLIC likeness::core)

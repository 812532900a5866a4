add_library(likeness_raycast
  embree_device.cpp
  triangle_queries.cpp
  ray_scene.cpp
)
add_library(likeness::raycast ALIAS likeness_raycast)
likeness_module(likeness_raycast raycast)
target_link_libraries(likeness_raycast PUBLIC likeness::mesh likeness::options PRIVATE embree TBB::tbb)

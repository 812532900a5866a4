add_library(likeness_spline
  cubic_basis.cpp
  surface_domain.cpp
  tensor_surface.cpp
  hierarchical_surface.cpp
  tessellate.cpp
  surface_json.cpp
  generic_head.cpp
  closest_parameter.cpp
  control_net.cpp
)
add_library(likeness::spline ALIAS likeness_spline)
likeness_module(likeness_spline spline)
target_link_libraries(likeness_spline PUBLIC likeness::core likeness::mesh)

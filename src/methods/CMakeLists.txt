# The reconstruction methods (seed 002's H-spline fit with its template, alignment, association, extra and
# vault dowels; seed 000's template-free network method; seed 001's cylinder projection).
add_library(likeness_methods
  cylinder_frame.cpp
  cylinder_method.cpp
  dowel_association.cpp
  extra_dowels.cpp
  head_alignment.cpp
  head_level_system.cpp
  head_mesh_fit.cpp
  head_modes.cpp
  inverse_square_interpolation.cpp
  network_subdivision.cpp
  reconstruction_method.cpp
  reconstructor.cpp
  statistical_fit.cpp
  template_free.cpp
  template_head.cpp
  template_modes.cpp
  tip_uncertainty.cpp
  vault_dowels.cpp
)
add_library(likeness::methods ALIAS likeness_methods)
likeness_module(likeness_methods methods)
target_link_libraries(likeness_methods PUBLIC likeness::forensic likeness::fitting likeness::spline likeness::raycast
                                              likeness::mesh likeness::core
                                       PRIVATE TBB::tbb)

add_library(likeness_forensic
  anatomical_frame.cpp
  assets_directory.cpp
  cylinder_frame.cpp
  cylinder_method.cpp
  depth_lookup.cpp
  distance_statistics.cpp
  dowel_association.cpp
  dowel_file.cpp
  dowel_mesh.cpp
  dowel_placement.cpp
  rhine_placement.cpp
  evaluation.cpp
  extra_dowels.cpp
  vault_dowels.cpp
  face_measures.cpp
  face_region.cpp
  frankfurt_horizontal.cpp
  head_alignment.cpp
  head_mesh_fit.cpp
  heatmap.cpp
  inverse_square_interpolation.cpp
  landmark_catalogue.cpp
  landmark_network.cpp
  landmark_picks.cpp
  naive_offset.cpp
  outer_surface.cpp
  projection_rays.cpp
  reconstructor.cpp
  reference_network.cpp
  skin_landmarks.cpp
  skull_model.cpp
  skull_projection.cpp
  skull_symmetry.cpp
  surface_distance.cpp
  template_free.cpp
  template_head.cpp
  tissue_depth_library.cpp
  tissue_depth_table.cpp
)
add_library(likeness::forensic ALIAS likeness_forensic)
target_link_libraries(likeness_forensic PUBLIC likeness::fitting likeness::raycast likeness::spline likeness::mesh likeness::core
                                        PRIVATE TBB::tbb)
# The source tree's assets/, found at run time when LIKENESS_ASSETS is not set (assets_directory.h).
target_compile_definitions(likeness_forensic PRIVATE LIKENESS_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

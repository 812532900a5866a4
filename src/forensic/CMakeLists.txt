add_library(likeness_forensic
  anatomical_frame.cpp
  assets_directory.cpp
  depth_lookup.cpp
  dowel_file.cpp
  dowel_mesh.cpp
  dowel_placement.cpp
  frankfurt_horizontal.cpp
  landmark_catalogue.cpp
  landmark_network.cpp
  landmark_picks.cpp
  projection_rays.cpp
  reference_network.cpp
  rhine_placement.cpp
  skin_landmarks.cpp
  skull_model.cpp
  skull_projection.cpp
  skull_symmetry.cpp
  tissue_depth_library.cpp
  tissue_depth_table.cpp
)
add_library(likeness::forensic ALIAS likeness_forensic)
likeness_module(likeness_forensic forensic)
target_link_libraries(likeness_forensic PUBLIC likeness::raycast likeness::mesh likeness::core)
# The source tree's assets/, found at run time when LIKENESS_ASSETS is not set (assets_directory.h).
target_compile_definitions(likeness_forensic PRIVATE LIKENESS_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

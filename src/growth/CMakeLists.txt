add_library(likeness_growth
  growth_landmark.cpp
  growth_landmark_file.cpp
  sparse_weights.cpp
  growth_weights.cpp
  growth_weights_file.cpp
  growth_model.cpp
  geodesic_distance.cpp
  automatic_weights.cpp
  growth_atlas.cpp
  atlas_targets.cpp
  interpenetration.cpp
  weight_brush.cpp
  weight_transfer.cpp
)
add_library(likeness::growth ALIAS likeness_growth)
likeness_module(likeness_growth growth)
target_link_libraries(likeness_growth PUBLIC likeness::raycast likeness::mesh likeness::core PRIVATE TBB::tbb)

# A reconstruction against a true skin: distances both ways, statistics, face regions, outer surfaces, heat
# maps, the naive baseline and seed 000's Table I measures. Needs neither splines nor fitting.
add_library(likeness_evaluation
  distance_statistics.cpp
  evaluation.cpp
  face_measures.cpp
  face_region.cpp
  heatmap.cpp
  naive_offset.cpp
  outer_surface.cpp
  surface_distance.cpp
  uncertainty_calibration.cpp
)
add_library(likeness::evaluation ALIAS likeness_evaluation)
likeness_module(likeness_evaluation evaluation)
target_link_libraries(likeness_evaluation PUBLIC likeness::raycast likeness::mesh likeness::core)

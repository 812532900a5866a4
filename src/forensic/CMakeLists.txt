add_library(likeness_forensic
  surface_distance.cpp
  distance_statistics.cpp
  face_region.cpp
  evaluation.cpp
  heatmap.cpp
  naive_offset.cpp
)
add_library(likeness::forensic ALIAS likeness_forensic)
target_link_libraries(likeness_forensic PUBLIC likeness::raycast likeness::mesh likeness::core)

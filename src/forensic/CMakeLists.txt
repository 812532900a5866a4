add_library(likeness_forensic
  skin_landmarks.cpp
  head_mesh_fit.cpp
  template_head.cpp
)
add_library(likeness::forensic ALIAS likeness_forensic)
target_link_libraries(likeness_forensic PUBLIC likeness::raycast likeness::spline likeness::mesh likeness::core
                                        PRIVATE TBB::tbb)

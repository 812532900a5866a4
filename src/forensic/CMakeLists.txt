add_library(likeness_forensic
  dowel_association.cpp
  dowel_file.cpp
  dowel_placement.cpp
  extra_dowels.cpp
  head_alignment.cpp
  landmark_network.cpp
  reconstructor.cpp
  similarity_fit.cpp
  skull_model.cpp
)
add_library(likeness::forensic ALIAS likeness_forensic)
target_link_libraries(likeness_forensic PUBLIC likeness::fitting likeness::raycast likeness::mesh PRIVATE TBB::tbb)

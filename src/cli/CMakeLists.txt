add_executable(likeness
  main.cpp
  demo_command.cpp
  segment_command.cpp
  snapshot_command.cpp
  snapshot_render.cpp
)
target_link_libraries(likeness PRIVATE likeness::fitting likeness::spline likeness::volume likeness::raycast likeness::mesh likeness::core CLI11::CLI11 PkgConfig::stb TBB::tbb)

add_executable(likeness
  main.cpp
  demo_command.cpp
  eval_command.cpp
  eval_landmarks.cpp
  grow_command.cpp
  place_command.cpp
  progress.cpp
  reconstruct_command.cpp
  segment_command.cpp
  snapshot_command.cpp
  snapshot_render.cpp
  tables_command.cpp
  template_command.cpp
  weights_command.cpp
)
target_link_libraries(likeness PRIVATE likeness::growth likeness::forensic likeness::fitting likeness::spline likeness::volume likeness::raycast
                                       likeness::mesh likeness::core CLI11::CLI11 PkgConfig::stb TBB::tbb)
# The sample case tools/setup.sh prepares (overridden at run time by LIKENESS_SAMPLE_DIR).
target_compile_definitions(likeness PRIVATE LIKENESS_DEFAULT_SAMPLE_DIR="${CMAKE_BINARY_DIR}/sample")

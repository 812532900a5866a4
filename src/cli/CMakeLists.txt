add_executable(likeness
  main.cpp
  demo_command.cpp
  eval_command.cpp
  frame_option.cpp
  grow_command.cpp
  place_command.cpp
  progress.cpp
  project_command.cpp
  reconstruct_command.cpp
  sample_directory.cpp
  segment_command.cpp
  snapshot_command.cpp
  snapshot_render.cpp
  tables_command.cpp
  template_command.cpp
  weights_command.cpp
)
likeness_module(likeness cli)
target_link_libraries(likeness PRIVATE likeness::project likeness::reconstruction likeness::growth likeness::methods likeness::evaluation likeness::forensic likeness::fitting likeness::spline likeness::volume likeness::raycast
                                       likeness::mesh likeness::core CLI11::CLI11 PkgConfig::stb TBB::tbb)
# The sample case tools/setup.sh prepares (overridden at run time by LIKENESS_SAMPLE_DIR).
target_compile_definitions(likeness PRIVATE LIKENESS_DEFAULT_SAMPLE_DIR="${CMAKE_BINARY_DIR}/sample")
# `likeness render` exists when the OpenGL renderer is built (LIKENESS_STUDIO).
if(TARGET likeness::render)
  target_sources(likeness PRIVATE render_command.cpp)
  target_link_libraries(likeness PRIVATE likeness::render)
  target_compile_definitions(likeness PRIVATE LIKENESS_WITH_RENDER)
endif()

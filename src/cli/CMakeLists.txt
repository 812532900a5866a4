add_executable(likeness
  main.cpp
  demo_command.cpp
  segment_command.cpp
)
target_link_libraries(likeness PRIVATE likeness::fitting likeness::spline likeness::volume likeness::mesh likeness::core CLI11::CLI11)

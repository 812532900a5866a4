add_executable(likeness
  main.cpp
  demo_command.cpp
  segment_command.cpp
  eval_command.cpp
  eval_landmarks.cpp
)
target_link_libraries(likeness PRIVATE likeness::forensic likeness::fitting likeness::spline likeness::volume likeness::mesh likeness::core CLI11::CLI11)

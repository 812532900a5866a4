# The case layer: a Case (skull, placed dowels, a depth set per variant, the method and its options), read
# from its inputs, reconstructed through the method interface, and the one reconstruction report. The CLI,
# the studio's document, `likeness project` and the benchmarks build on it.
add_library(likeness_reconstruction
  case_inputs.cpp
  face_uncertainty.cpp
  load_case.cpp
  make_method.cpp
  missing_landmarks.cpp
  reconstruction_report.cpp
  template_library.cpp
)
add_library(likeness::reconstruction ALIAS likeness_reconstruction)
likeness_module(likeness_reconstruction reconstruction)
target_link_libraries(likeness_reconstruction PUBLIC likeness::methods likeness::evaluation likeness::forensic likeness::mesh
                                                     likeness::core)

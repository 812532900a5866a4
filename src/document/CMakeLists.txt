# The studio's document, its undoable commands and the project file: no GL and no ImGui, so it builds (and
# its tests run) whatever LIKENESS_STUDIO says; the studio's window and panels (src/studio) link it.
add_library(likeness_document
  case_commands.cpp
  case_document.cpp
  command_stack.cpp
  document.cpp
  dowel_commands.cpp
  growth_colours.cpp
  growth_commands.cpp
  sculpt.cpp
  sculpt_commands.cpp
)
add_library(likeness::document ALIAS likeness_document)
likeness_module(likeness_document document)
target_link_libraries(likeness_document PUBLIC likeness::project likeness::reconstruction likeness::methods likeness::evaluation likeness::forensic likeness::growth
                                               likeness::fitting likeness::spline likeness::raycast likeness::mesh
                                               likeness::core)


# The studio's document, commands and project file: no GL and no ImGui, so it builds (and its tests run)
# whatever LIKENESS_STUDIO says; the window and panels link it.
add_library(likeness_studio_document
  case_commands.cpp
  case_document.cpp
  command_stack.cpp
  document.cpp
  dowel_commands.cpp
  project_file.cpp
  sculpt.cpp
  sculpt_commands.cpp
)
add_library(likeness::studio_document ALIAS likeness_studio_document)
target_link_libraries(likeness_studio_document PUBLIC likeness::forensic likeness::fitting likeness::spline likeness::raycast
                                                      likeness::mesh likeness::core)

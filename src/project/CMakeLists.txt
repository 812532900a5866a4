# The studio project as plain data (everything the artist chose, nothing derived) and its file,
# likeness-project/1: what the studio's document edits and saves, and what `likeness project` writes and fits.
add_library(likeness_project
  project_case.cpp
  project_file.cpp
)
add_library(likeness::project ALIAS likeness_project)
likeness_module(likeness_project project)
target_link_libraries(likeness_project PUBLIC likeness::reconstruction likeness::evaluation likeness::methods likeness::growth
                                              likeness::fitting likeness::forensic likeness::core)

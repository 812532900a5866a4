add_library(likeness_forensic
  assets_directory.cpp
  landmark_catalogue.cpp
  tissue_depth_table.cpp
  tissue_depth_library.cpp
  depth_lookup.cpp
)
add_library(likeness::forensic ALIAS likeness_forensic)
target_link_libraries(likeness_forensic PUBLIC likeness::core)
# The source tree's assets/, found at run time when LIKENESS_ASSETS is not set (assets_directory.h).
target_compile_definitions(likeness_forensic PRIVATE LIKENESS_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

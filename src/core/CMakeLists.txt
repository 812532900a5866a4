add_library(likeness_core
  error.cpp
  anatomical_frame.cpp
  atomic_file.cpp
  output_set.cpp
  temporary_file.cpp
  base64.cpp
  json_file.cpp
  log.cpp
  png_file.cpp
  printf_string.cpp
  resource_directory.cpp
  sha256.cpp
  similarity_fit.cpp
  stopwatch.cpp
)
add_library(likeness::core ALIAS likeness_core)
likeness_module(likeness_core core)
target_link_libraries(likeness_core PUBLIC likeness::options Eigen3::Eigen nlohmann_json::nlohmann_json)
target_link_libraries(likeness_core PRIVATE OpenSSL::Crypto PkgConfig::stb)

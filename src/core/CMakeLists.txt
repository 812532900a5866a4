add_library(likeness_core
  error.cpp
  atomic_file.cpp
  base64.cpp
  json_file.cpp
  log.cpp
  png_file.cpp
  resource_directory.cpp
  sha256.cpp
  similarity_fit.cpp
  stopwatch.cpp
)
add_library(likeness::core ALIAS likeness_core)
target_include_directories(likeness_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(likeness_core PUBLIC likeness::options Eigen3::Eigen nlohmann_json::nlohmann_json)
target_link_libraries(likeness_core PRIVATE OpenSSL::Crypto PkgConfig::stb)

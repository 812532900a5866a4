#pragma once
// Paths and helpers shared by the catalogue and depth-table tests.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace likeness::test {

// The source tree's assets/ (what the CLI finds when LIKENESS_ASSETS is unset).
inline std::string assets() {
    return std::string(LIKENESS_SOURCE_DIR) + "/assets";
}

// Writes `text` to a fresh file in the temp directory and returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
    const std::filesystem::path p = std::filesystem::temp_directory_path() / ("likeness_tables_" + name);
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

}  // namespace likeness::test

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "mesh/mesh_reader.h"

using namespace likeness;
using namespace likeness::mesh;

// Every file in tests/data/mesh/broken/ is malformed on purpose (truncated, wrong counts,
// NaN/inf, indices out of range, non-UTF-8 bytes, empty, ...): each must give a likeness::Error
// that names the file, never a crash and never a silently accepted mesh.
TEST_CASE("broken mesh corpus: every file is rejected with an Error naming it", "[mesh][broken]") {
    const std::filesystem::path folder = std::filesystem::path(LIKENESS_SOURCE_DIR) / "tests/data/mesh/broken";
    REQUIRE(std::filesystem::is_directory(folder));
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    CHECK(files.size() >= 12);
    for (const auto& file : files) {
        INFO(file.filename().string());
        bool threw = false;
        try {
            readMesh(file.string());
        } catch (const Error& e) {
            threw = true;
            INFO(e.what());
            CHECK(std::string(e.what()).find(file.filename().string()) != std::string::npos);
        }
        CHECK(threw);
    }
}

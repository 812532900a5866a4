#include <catch2/catch.hpp>

#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"

using namespace likeness;
namespace fs = std::filesystem;

TEST_CASE("atomic save replaces the file, and a failed save leaves the old one intact", "[core][atomic]") {
    const fs::path dir = fs::temp_directory_path() / "likeness_atomic_test";
    fs::create_directories(dir);
    const std::string path = (dir / "project.json").string();
    writeFileAtomic(path, std::string("first"));
    CHECK(readFile(path) == "first");
    writeFileAtomic(path, std::string("second"));
    CHECK(readFile(path) == "second");
    // The writer fails halfway: the old content survives and no temporary file is left behind.
    CHECK_THROWS(writeFileAtomic(path, [](std::ostream& out) {
        out << "partial";
        throw std::runtime_error("interrupted");
    }));
    CHECK(readFile(path) == "second");
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
    CHECK(files == 1);
    // An unwritable destination: an error naming the path.
    CHECK_THROWS_WITH(writeFileAtomic((dir / "missing" / "x.json").string(), std::string("x")),
                      Catch::Contains("missing/x.json"));
    fs::remove_all(dir);
}

TEST_CASE("reading a missing file names it", "[core][atomic]") {
    CHECK_THROWS_AS(readFile("/nonexistent/likeness.txt"), Error);
    CHECK_THROWS_WITH(readFile("/nonexistent/likeness.txt"), Catch::Contains("/nonexistent/likeness.txt"));
}

#include <catch2/catch.hpp>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_file.h"

using namespace likeness;

TEST_CASE("broken JSON gives an error naming the file", "[core][json]") {
    const std::string path = (std::filesystem::temp_directory_path() / "likeness_broken.json").string();
    writeFileAtomic(path, std::string("{\"format\": \"x\", "));
    CHECK_THROWS_WITH(readJsonFile(path), Catch::Contains(path) && Catch::Contains("not valid JSON"));
    std::filesystem::remove(path);
}

TEST_CASE("format and field checks name what was expected", "[core][json]") {
    const Json doc = Json::parse(R"({"format": "likeness-dowels/1", "p": [1, 2]})");
    CHECK_NOTHROW(requireFormat(doc, "likeness-dowels/1", "d.json"));
    CHECK_THROWS_WITH(requireFormat(doc, "likeness-hspline/1", "d.json"), Catch::Contains("expected \"likeness-hspline/1\""));
    CHECK_THROWS_WITH(requireField(doc, "dowels", "d.json"), Catch::Contains("missing field 'dowels'"));
    CHECK_THROWS_WITH(vec3FromJson(doc["p"], "d.json: p"), Catch::Contains("[x, y, z]"));
    CHECK(vec3FromJson(Json::parse("[1, 2.5, -3]"), "x") == Vec3(1, 2.5, -3));
}

#include <catch2/catch.hpp>

#include <filesystem>

#include "core/error.h"
#include "spline/surface_json.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::spline;

TEST_CASE("JSON round trip is exact", "[spline][json]") {
    HierarchicalSurface h = likeness::testing::detailedHead();
    h.refine(2, {{30, 20}, {31, 20}, {30, 21}, {31, 21}, {32, 21}});
    h.setOffset(3, 62, 42, Vec3(0.125, -1.0 / 3.0, 2.718281828459045));
    const std::string path = (std::filesystem::temp_directory_path() / "likeness_surface_roundtrip.json").string();
    saveSurface(path, h);
    const HierarchicalSurface back = loadSurface(path);
    std::filesystem::remove(path);
    REQUIRE(back.levelCount() == h.levelCount());
    CHECK(back.level0Unknowns() == h.level0Unknowns());
    for (int l = 1; l < h.levelCount(); ++l) {
        CHECK(back.refinedCells(l) == h.refinedCells(l));
        const auto pts = h.activeControlPoints(l);
        REQUIRE(back.activeControlPoints(l) == pts);
        for (const auto& [i, j] : pts) CHECK(back.offset(l, i, j) == h.offset(l, i, j));
    }
    CHECK(back.flattened().controlPoints() == h.flattened().controlPoints());
    CHECK(surfaceToJson(back).dump() == surfaceToJson(h).dump());
}

TEST_CASE("malformed surface files give errors naming the file and field", "[spline][json]") {
    const Json good = surfaceToJson(makeGenericHead());
    Json bad = good;
    bad["format"] = "something-else/1";
    CHECK_THROWS_WITH(surfaceFromJson(bad, "head.json"), Catch::Contains("head.json") && Catch::Contains("format"));
    bad = good;
    bad["level0"].erase(bad["level0"].begin());
    CHECK_THROWS_WITH(surfaceFromJson(bad, "head.json"), Catch::Contains("level0"));
    bad = good;
    bad.erase("domain");
    CHECK_THROWS_WITH(surfaceFromJson(bad, "head.json"), Catch::Contains("domain"));
    bad = good;
    bad["levels"] = Json::array({{{"refined_cells", {{0, 0}}}, {"offsets", {{0, 0, 1.0}}}}});
    CHECK_THROWS_WITH(surfaceFromJson(bad, "head.json"), Catch::Contains("[i, j, x, y, z]"));
    // More levels than a surface may have: refused before any is built (each holds 4 times the last's points).
    bad = good;
    bad["levels"] = Json::array();
    for (int l = 1; l < 13; ++l) bad["levels"].push_back({{"refined_cells", Json::array()}, {"offsets", Json::array()}});
    CHECK_THROWS_WITH(surfaceFromJson(bad, "head.json"), Catch::Contains("head.json: levels: expected a list of at most 7"));
    // An index far outside a periodic row is not wrapped into it.
    bad = good;
    bad["levels"] = Json::array({{{"refined_cells", {{0, 0}}}, {"offsets", {{1000000005, 0, 1.0, 0.0, 0.0}}}}});
    CHECK_THROWS_WITH(surfaceFromJson(bad, "head.json"), Catch::Contains("(1000000005, 0) of level 1 is not active"));
    CHECK_THROWS_WITH(loadSurface("/nonexistent/head.json"), Catch::Contains("/nonexistent/head.json"));
}

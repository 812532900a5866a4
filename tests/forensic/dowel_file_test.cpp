// The dowel file: round trip and clear errors for broken files.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "forensic/dowel_file.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

std::string writeText(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / ("likeness_dowels_" + name + ".json");
    std::ofstream(path) << text;
    return path.string();
}

std::string errorOf(const std::string& text) {
    const std::string path = writeText("bad", text);
    try {
        readDowelFile(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("A dowel file round-trips names, positions, directions, depths, (u,v) and sets", "[dowels]") {
    DowelSet set;
    set.landmarkSet = "rhine";
    Dowel a;
    a.name = "nasion";
    a.position = Vec3(1.5, 20.25, 80.125);
    a.direction = Vec3(0, 0.6, 0.8);
    a.hasDirection = true;
    a.depthMm = 6.5;
    Dowel b;
    b.position = Vec3(-30, 0, 60);
    b.uv = Vec2(0.45, 0.5);
    b.set = "cheek";
    set.dowels = {a, b};
    const std::string path = writeText("roundtrip", "");
    writeDowelFile(path, set);
    const DowelSet back = readDowelFile(path);
    REQUIRE(back.dowels.size() == 2);
    CHECK(back.landmarkSet == "rhine");
    CHECK(back.dowels[0].name == "nasion");
    CHECK(back.dowels[0].position == a.position);
    CHECK((back.dowels[0].direction - a.direction).norm() < 1e-15);
    CHECK(back.dowels[0].hasDirection);
    CHECK(*back.dowels[0].depthMm == 6.5);
    CHECK((back.dowels[0].tip() - (a.position + 6.5 * a.direction)).norm() < 1e-12);
    CHECK_FALSE(back.dowels[1].hasDirection);
    CHECK_FALSE(back.dowels[1].depthMm);
    CHECK(*back.dowels[1].uv == Vec2(0.45, 0.5));
    CHECK(back.dowels[1].set == "cheek");
    CHECK(back.find("nasion") == &back.dowels[0]);
    CHECK(back.find("gonion-l") == nullptr);
}

TEST_CASE("Broken dowel files give errors naming the file, the dowel and the field", "[dowels]") {
    const std::string head = R"({"format": "likeness-dowels/1", "units": "mm", "dowels": [)";
    CHECK_THAT(errorOf(R"({"format": "likeness-dowels/2", "dowels": []})"), Catch::Contains("format"));
    CHECK_THAT(errorOf(R"({"format": "likeness-dowels/1", "units": "cm", "dowels": [{"position": [0,0,0]}]})"),
               Catch::Contains("units must be"));
    CHECK_THAT(errorOf(head + "]}"), Catch::Contains("non-empty"));
    CHECK_THAT(errorOf(head + R"({"name": "nasion"}]})"), Catch::Contains("'nasion'") && Catch::Contains("position"));
    CHECK_THAT(errorOf(head + R"({"name": "a", "position": [0, 0, 0], "direction": [0, 0, 0]}]})"),
               Catch::Contains("zero length"));
    CHECK_THAT(errorOf(head + R"({"name": "a", "position": [0, 0, 0], "depth_mm": -2}]})"),
               Catch::Contains("negative"));
    CHECK_THAT(errorOf(head + R"({"name": "a", "position": [0, 0]}]})"), Catch::Contains("dowel 0"));
    CHECK_THAT(errorOf(head + R"({"name": "a", "position": [0,0,0]}, {"name": "a", "position": [1,0,0]}]})"),
               Catch::Contains("duplicate"));
    CHECK_THAT(errorOf(head + R"({"position": [0, 0, 0], "uv": [0.5]}]})"), Catch::Contains("uv"));
    CHECK_THAT(errorOf("{not json"), Catch::Contains("likeness_dowels_bad.json"));
}

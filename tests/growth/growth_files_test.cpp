// Growth landmark and weights files: round trips, atomic saves, and errors that name the file and field.
#include <cstdio>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "growth/automatic_weights.h"
#include "growth/growth_landmark_file.h"
#include "growth/growth_weights_file.h"
#include "growth_fixtures.h"

using namespace likeness;
using namespace likeness::growth;

namespace {

GrowthLandmarkSet sampleSet() {
    GrowthLandmarkSet set;
    set.mesh = "skull.ply";
    set.interpolation = Interpolation::Smooth;
    set.landmarks.push_back({"nasion", 12, {{6.0, Vec3(0.1, 60.25, 80.5)}, {12.0, Vec3(0.0, 64.0, 86.125)}}, 35.0});
    set.landmarks.push_back(
        {"menton", 3, {{6.5, Vec3(0, -40, 70)}, {9, Vec3(0, -44, 72)}, {16, Vec3(0, -55, 78)}}, std::nullopt});
    return set;
}

void requireSameWeights(const GrowthWeights& a, const GrowthWeights& b) {
    REQUIRE(a.vertexCount == b.vertexCount);
    REQUIRE(a.layers.size() == b.layers.size());
    CHECK(a.noGrowth == b.noGrowth);
    for (std::size_t i = 0; i < a.layers.size(); ++i) {
        CHECK(a.layers[i].landmark == b.layers[i].landmark);
        CHECK(a.layers[i].vertex == b.layers[i].vertex);
        for (int v = 0; v < static_cast<int>(a.vertexCount); ++v) {
            REQUIRE(a.layers[i].expansion.get(v) == b.layers[i].expansion.get(v));
            REQUIRE(a.layers[i].shift.get(v) == b.layers[i].shift.get(v));
        }
    }
}

}  // namespace

TEST_CASE("growth landmarks round-trip through likeness-growth-landmarks/1", "[growth][files]") {
    const std::string path = test::tempPath("landmarks.json");
    writeGrowthLandmarks(path, sampleSet());
    const GrowthLandmarkSet back = readGrowthLandmarks(path);
    CHECK(back.mesh == "skull.ply");
    CHECK(back.interpolation == Interpolation::Smooth);
    REQUIRE(back.landmarks.size() == 2);
    CHECK(back.landmarks[0].name == "nasion");
    CHECK(back.landmarks[0].vertex == 12);
    CHECK(back.landmarks[0].radiusMm == 35.0);
    CHECK_FALSE(back.landmarks[1].radiusMm);
    REQUIRE(back.landmarks[1].keyframes.size() == 3);
    CHECK(back.landmarks[1].keyframes[2].age == 16.0);
    CHECK(back.landmarks[0].keyframes[1].position == Vec3(0.0, 64.0, 86.125));
    CHECK(back.find("menton") == &back.landmarks[1]);
    std::remove(path.c_str());
}

TEST_CASE("bad growth landmark files give errors naming the file, landmark and field", "[growth][files]") {
    const std::string path = test::tempPath("bad-landmarks.json");
    const auto fails = [&](const std::string& text, const std::string& expected) {
        test::writeText(path, text);
        CHECK_THROWS_WITH(readGrowthLandmarks(path), Catch::Contains(path) && Catch::Contains(expected));
    };
    const std::string head = R"({"format": "likeness-growth-landmarks/1", "landmarks": [)";
    fails(R"({"format": "likeness-dowels/1", "landmarks": []})", "expected \"likeness-growth-landmarks/1\"");
    fails(head + "]}", "'landmarks' must be a non-empty array");
    fails(head + R"({"vertex": 1, "keyframes": [{"age": 6, "position": [0,0,0]}]}]})", "missing field 'name'");
    fails(head + R"({"name": "n", "vertex": -1, "keyframes": [{"age": 6, "position": [0,0,0]}]}]})", "('n'): 'vertex'");
    fails(head + R"({"name": "n", "vertex": 1, "keyframes": []}]})", "'keyframes' must be a non-empty array");
    fails(
        head +
            R"({"name": "n", "vertex": 1, "keyframes": [{"age": 8, "position": [0,0,0]}, {"age": 6, "position": [0,0,0]}]}]})",
        "keyframe 1: ages must be strictly ascending");
    fails(head + R"({"name": "n", "vertex": 1, "keyframes": [{"age": 8, "position": [0,0]}]}]})",
          "keyframe 0 position");
    fails(head + R"({"name": "n", "vertex": 1, "radius_mm": 0, "keyframes": [{"age": 8, "position": [0,0,0]}]}]})",
          "'radius_mm' must be a positive number");
    fails(head + R"({"name": "n", "vertex": 1, "keyframes": [{"age": 8, "position": [0,0,0]}]},
                    {"name": "n", "vertex": 2, "keyframes": [{"age": 8, "position": [0,0,0]}]}]})",
          "duplicate name");
    fails(R"({"format": "likeness-growth-landmarks/1", "units": "cm", "landmarks": []})", "'units' must be \"mm\"");
    fails("{\"format\": ", "not valid JSON");
    std::remove(path.c_str());
}

TEST_CASE("landmarks outside the mesh are refused by name", "[growth][files]") {
    const mesh::TriangleMesh m = test::sphere(1, 10.0);
    GrowthLandmarkSet set = sampleSet();
    set.landmarks[0].vertex = static_cast<int>(m.vertexCount());
    CHECK_THROWS_WITH(checkLandmarksOnMesh(set, m, "L.json"), Catch::Contains("L.json: landmark 'nasion'"));
}

TEST_CASE("growth weights round-trip exactly through likeness-growth-weights/1", "[growth][files]") {
    const mesh::TriangleMesh m = test::sphere(4, 60.0);
    std::vector<GrowthLandmark> ls = {test::landmarkAt(m, 0, Vec3::Zero(), "a"),
                                      test::landmarkAt(m, 1000, Vec3::Zero(), "b"),
                                      test::landmarkAt(m, 2561, Vec3::Zero(), "c")};
    AutoWeightOptions o;
    o.radiusMm = 70.0;
    o.expansionShare = 0.3;
    GrowthWeights w = automaticWeights(m, ls, o);
    w.layers[1].expansion.set(5, 0.123456789f);  // not a falloff value: every bit must survive
    w.noGrowth.assign(m.vertexCount(), 0);
    w.noGrowth[0] = w.noGrowth[200] = w.noGrowth[2561] = 1;
    w.addLayers("empty", -1);
    const std::string path = test::tempPath("weights.json");
    writeGrowthWeights(path, w, "sphere.ply");
    requireSameWeights(readGrowthWeights(path), w);
    std::remove(path.c_str());
}

TEST_CASE("bad growth weights files give errors naming the file, layer and field", "[growth][files]") {
    const std::string path = test::tempPath("bad-weights.json");
    const auto fails = [&](const std::string& text, const std::string& expected) {
        test::writeText(path, text);
        CHECK_THROWS_WITH(readGrowthWeights(path), Catch::Contains(path) && Catch::Contains(expected));
    };
    const std::string head = R"({"format": "likeness-growth-weights/1", "vertex_count": 10, "layers": [)";
    const std::string empty = R"({"count": 0, "vertices": "", "weights": ""})";
    // Vertices 1 and 3 (gaps 1, 2) and weights 0.5, 0.25 as float32 little-endian.
    const std::string two = R"({"count": 2, "vertices": "AQI=", "weights": "AAAAPwAAgD4="})";
    fails(R"({"format": "likeness-growth-weights/1", "layers": []})", "missing field 'vertex_count'");
    fails(head + R"({"expansion": )" + empty + R"(, "shift": )" + empty + "}]}", "layer 0: missing field 'landmark'");
    fails(head + R"({"landmark": "a", "expansion": )" + empty + "}]}", "layer 0 ('a'): missing field 'shift'");
    fails(head + R"({"landmark": "a", "expansion": {"count": 1, "vertices": "A*==", "weights": ""}, "shift": )" +
              empty + "}]}",
          "('a') expansion vertices: not valid base64");
    fails(
        head +
            R"({"landmark": "a", "expansion": {"count": 3, "vertices": "AQI=", "weights": "AAAAPwAAgD4="}, "shift": )" +
            empty + "}]}",
        "holds 2 vertices, 'count' says 3");
    fails(head +
              R"({"landmark": "a", "expansion": {"count": 2, "vertices": "AQI=", "weights": "AAAAPw=="}, "shift": )" +
              empty + "}]}",
          "('a') expansion weights: 4 bytes, expected 4 x count = 8");
    fails(head +
              R"({"landmark": "a", "expansion": {"count": 1, "vertices": "Cw==", "weights": "AAAAPw=="}, "shift": )" +
              empty + "}]}",
          "vertex 11 is outside vertex_count 10");
    fails(head +
              R"({"landmark": "a", "expansion": {"count": 1, "vertices": "AQ==", "weights": "AADAfw=="}, "shift": )" +
              empty + "}]}",
          "weight of vertex 1 is not finite");
    fails(head + R"({"landmark": "a", "expansion": )" + two + R"(, "shift": )" + empty + R"(},
                    {"landmark": "a", "expansion": )" +
              empty + R"(, "shift": )" + empty + "}]}",
          "layer 1 ('a'): duplicate landmark");
    test::writeText(path,
                    head + R"({"landmark": "a", "vertex": 3, "expansion": )" + two + R"(, "shift": )" + empty + "}]}");
    const GrowthWeights ok = readGrowthWeights(path);
    CHECK(ok.layers[0].expansion.get(1) == 0.5f);
    CHECK(ok.layers[0].expansion.get(3) == 0.25f);
    CHECK(ok.layers[0].expansion.nonZeroCount() == 2);
    std::remove(path.c_str());
}

TEST_CASE("growth files are saved through a temporary file: a failed save names the path and leaves no file",
          "[growth][files]") {
    const std::string dir = test::tempPath("no-such-folder");
    CHECK_THROWS_WITH(writeGrowthLandmarks(dir + "/l.json", sampleSet()), Catch::Contains(dir + "/l.json"));
    GrowthWeights w;
    w.vertexCount = 3;
    CHECK_THROWS_WITH(writeGrowthWeights(dir + "/w.json", w), Catch::Contains(dir + "/w.json"));
    CHECK_FALSE(std::filesystem::exists(dir));
    // Overwriting keeps the file whole: the new content replaces the old in one rename.
    const std::string path = test::tempPath("overwrite.json");
    writeGrowthLandmarks(path, sampleSet());
    GrowthLandmarkSet one = sampleSet();
    one.landmarks.resize(1);
    writeGrowthLandmarks(path, one);
    CHECK(readGrowthLandmarks(path).landmarks.size() == 1);
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
        CHECK(e.path().filename().string().rfind(
                  "likeness_growth_" + std::to_string(::getpid()) + "_overwrite.json.tmp", 0) == std::string::npos);
    std::remove(path.c_str());
}

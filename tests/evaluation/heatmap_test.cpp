#include <catch2/catch.hpp>

#include "evaluation/heatmap.h"
#include "forensic/forensic_fixtures.h"
#include "raycast/raycast_fixtures.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::evaluation;

TEST_CASE("heat-map colours diverge from white and saturate at the clamp", "[forensic][heatmap]") {
    CHECK(heatmapColor(0.0) == mesh::Rgb8{255, 255, 255});
    CHECK(heatmapColor(5.0) == mesh::Rgb8{255, 0, 0});
    CHECK(heatmapColor(12.0) == mesh::Rgb8{255, 0, 0});
    CHECK(heatmapColor(-5.0) == mesh::Rgb8{0, 0, 255});
    CHECK(heatmapColor(-2.5) == mesh::Rgb8{128, 128, 255});  // 255 * 0.5 rounds to 128
    CHECK(heatmapColor(1.0) == mesh::Rgb8{255, 204, 204});
    CHECK(heatmapColor(1.0, 2.0) == mesh::Rgb8{255, 128, 128});
}

TEST_CASE("a heat map on concentric spheres has one colour, grey outside the region", "[forensic][heatmap]") {
    const mesh::TriangleMesh truth = testing::icosphere(4, 100.0, Vec3(0, 0, 20));
    const raycast::RayScene outside(testing::icosphere(4, 103.0, Vec3(0, 0, 20)));
    const mesh::TriangleMesh all = heatmapMesh(truth, outside, nullptr);
    REQUIRE(all.colors.size() == truth.vertexCount());
    CHECK(all.positions == truth.positions);
    CHECK(all.faces == truth.faces);
    for (const mesh::Rgb8& c : all.colors) CHECK(c == mesh::Rgb8{255, 102, 102});  // 3 of 5 mm: 255 * 0.4

    const raycast::RayScene inside(testing::icosphere(4, 99.0, Vec3(0, 0, 20)));
    const FaceRegion region(test::syntheticLandmarks());
    HeatmapOptions o;
    o.outsideRegion = {10, 20, 30};
    const mesh::TriangleMesh face = heatmapMesh(truth, inside, &region, o);
    int grey = 0, blue = 0;
    for (std::size_t i = 0; i < face.vertexCount(); ++i) {
        if (region.contains(face.positions[i])) {
            CHECK(face.colors[i] == mesh::Rgb8{204, 204, 255});  // 1 mm inside
            ++blue;
        } else {
            CHECK(face.colors[i] == mesh::Rgb8{10, 20, 30});
            ++grey;
        }
    }
    CHECK(grey > 0);
    CHECK(blue > 0);
}

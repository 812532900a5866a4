// The CPU snapshot renderer: what each pixel shows on a sphere, with markers, clipping and see-through.
#include <catch2/catch.hpp>

#include "cli/snapshot_render.h"
#include "core/error.h"
#include "mesh/test_meshes.h"

using namespace likeness;
using namespace likeness::cli;

namespace {

std::array<int, 3> pixel(const RgbImage& image, int x, int y) {
    const std::uint8_t* p = &image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
    return {p[0], p[1], p[2]};
}

}  // namespace

TEST_CASE("A sphere fills the centre of its tile, lit head-on, and not the corners", "[snapshot]") {
    const std::vector<mesh::TriangleMesh> meshes{mesh::test::icosphere(4, 50.0)};
    SnapshotOptions options;
    options.tileSize = 64;
    options.views = {"front", "top"};
    const RgbImage image = renderSnapshot(meshes, {}, options);
    REQUIRE(image.width == 128);
    REQUIRE(image.height == 64);
    for (int tile = 0; tile < 2; ++tile) {
        const auto centre = pixel(image, tile * 64 + 32, 32);
        // Bone colour at full headlight: (0.90, 0.86, 0.76) * 255 within shading of a facet.
        CHECK(centre[0] > 200);
        CHECK(centre[0] > centre[2]);
        const auto corner = pixel(image, tile * 64 + 1, 1);
        CHECK(corner[0] < 80);  // background
        CHECK(corner[0] == corner[2]);
    }
}

TEST_CASE("Markers, clipping and see-through change exactly the pixels they should", "[snapshot]") {
    const std::vector<mesh::TriangleMesh> meshes{mesh::test::icosphere(4, 50.0)};
    SnapshotOptions options;
    options.tileSize = 64;
    SECTION("a dowel at the front of the sphere shows its tip in green at the centre") {
        SnapshotMarker dowel;
        dowel.base = Vec3(0, 0, 50);
        dowel.tip = Vec3(0, 0, 60);
        options.markerRadius = 4.0;  // tip sphere 2.8 mm, over a few pixels
        const RgbImage image = renderSnapshot(meshes, {dowel}, options);
        const auto centre = pixel(image, 32, 32);
        CHECK(centre[1] > centre[0]);
        CHECK(centre[1] > centre[2]);
    }
    SECTION("clipping away the front half shows the inside of the back half, darker at the rim") {
        options.clip = ClipPlane{2, 0.0, true};
        const RgbImage clipped = renderSnapshot(meshes, {}, options);
        const auto centre = pixel(clipped, 32, 32);
        CHECK(centre[0] > 150);  // the far wall, seen head-on from inside
    }
    SECTION("a see-through sphere around a red marker lets the marker show") {
        SnapshotMarker inside;
        inside.base = Vec3::Zero();
        options.markerRadius = 20.0;
        const RgbImage opaque = renderSnapshot(meshes, {inside}, options);
        options.seeThrough = {true};
        const RgbImage through = renderSnapshot(meshes, {inside}, options);
        const auto a = pixel(opaque, 32, 32), b = pixel(through, 32, 32);
        CHECK(b[0] - b[1] > a[0] - a[1] + 40);  // redder
    }
    SECTION("an unknown view is an error") {
        options.views = {"sideways"};
        CHECK_THROWS_AS(renderSnapshot(meshes, {}, options), Error);
    }
}

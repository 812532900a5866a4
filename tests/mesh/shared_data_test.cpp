#include <catch2/catch.hpp>

#include "mesh/connected_components.h"
#include "mesh/mesh_reader.h"
#include "mesh/skull_scale.h"
#include "shared_data.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

// Real meshes read in place from ../shared/data (see each folder's README.txt for the figures).
TEST_CASE("mean skull and skin (Bielefeld, mm): counts and bounding boxes", "[mesh][shared]") {
    const std::string data = likeness::testing::sharedDataRoot().string();
    const TriangleMesh skull = readMesh(data + "/mean-skull-skin/skull.obj", {1.0, true});
    CHECK(skull.vertexCount() == Approx(69122).epsilon(0.01));
    CHECK(skull.faceCount() == Approx(138496).epsilon(0.01));
    CHECK(plausibleSkullSize(skull.bounds()));
    CHECK(suggestSkullScale(skull) == 1.0);
    const Vec3 s = skull.bounds().size();
    CHECK(s.x() == Approx(139).margin(5));  // README: x -71..68, y -96..99, z -106..91
    CHECK(s.y() == Approx(195).margin(5));
    CHECK(s.z() == Approx(197).margin(5));

    const TriangleMesh skin = readMesh(data + "/mean-skull-skin/skin.obj");
    CHECK(skin.vertexCount() == Approx(24574).epsilon(0.01));
    CHECK(skin.faceCount() == Approx(48808).epsilon(0.01));
    const Vec3 k = skin.bounds().size();
    CHECK(k.x() == Approx(175).margin(5));  // README: x -88..87, y -113..105, z -112..112
    CHECK(k.y() == Approx(218).margin(5));
    CHECK(k.z() == Approx(224).margin(5));
    // The skin encloses the skull.
    CHECK(skin.bounds().min.cwiseMin(skull.bounds().min) == skin.bounds().min);
}

// Segmentation of real CT heads read in place from the shared data (and the CGAL skull when
// LIKENESS_CGAL_SKULL names skull_2.9.inr): closed manifold skull and skin surfaces of plausible size,
// with the skin enclosing the skull.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "mesh/mesh_topology.h"
#include "raycast/ray_scene.h"
#include "test_volumes.h"
#include "volume/inr_reader.h"
#include "volume/nrrd_reader.h"
#include "volume/tissue_surface.h"

using namespace likeness;
using namespace likeness::volume;

namespace {

void checkClosedManifold(const mesh::TriangleMesh& m) {
    const mesh::EdgeCounts e = mesh::countEdges(m);
    CHECK(e.boundaryEdges == 0);
    CHECK(e.nonManifoldEdges == 0);
    CHECK(e.inconsistentEdges == 0);
    CHECK(m.signedVolume() > 0.0);
}

// Share of (up to `samples` evenly spread) skull vertices that are not inside the skin.
double shareOutside(const mesh::TriangleMesh& skull, const mesh::TriangleMesh& skin, std::size_t samples) {
    const raycast::RayScene scene(skin);
    const std::size_t step = std::max<std::size_t>(1, skull.vertexCount() / samples);
    std::size_t outside = 0, tested = 0;
    for (std::size_t v = 0; v < skull.vertexCount(); v += step, ++tested) outside += !scene.isInside(skull.positions[v]);
    return static_cast<double>(outside) / static_cast<double>(tested);
}

void checkBox(const mesh::TriangleMesh& m, const Vec3& lo, const Vec3& hi) {
    const Vec3 size = m.bounds().size();
    INFO("box " << size.transpose() << " mm, " << m.faceCount() << " faces");
    for (int a = 0; a < 3; ++a) {
        CHECK(size[a] >= lo[a]);
        CHECK(size[a] <= hi[a]);
    }
}

}  // namespace

TEST_CASE("headsq: skull and skin, the skin enclosing the skull", "[volume][data][slow]") {
    const std::string data = likeness::testing::sharedDataDir();
    if (data.empty()) {
        WARN("LIKENESS_SHARED_DATA not set or missing: skipping headsq");
        return;
    }
    const Volume ct = readNrrd(data + "/headsq/quarter.nhdr");
    const TissueSurface skull = extractBoneSurface(ct, {1150.0});
    const TissueSurface skin = extractSkinSurface(ct, {500.0});
    checkClosedManifold(skull.mesh);
    checkClosedManifold(skin.mesh);
    CHECK(likeness::testing::meshComponentCount(skin.mesh) == 1);
    checkBox(skull.mesh, Vec3(0, 0, 0), Vec3(1000, 1000, 1000));
    checkBox(skin.mesh, Vec3(0, 0, 0), Vec3(1000, 1000, 1000));
    const double outside = shareOutside(skull.mesh, skin.mesh, 20000);
    INFO("skull vertices outside the skin: " << 100.0 * outside << " %");
    CHECK(outside <= 0.01);
}

TEST_CASE("cthead: the skin is the head's, not the wrapping sheet, and encloses the skull", "[volume][data][slow]") {
    const std::string data = likeness::testing::sharedDataDir();
    if (data.empty()) {
        WARN("LIKENESS_SHARED_DATA not set or missing: skipping cthead");
        return;
    }
    const Volume ct = readNrrd(data + "/cthead/CThead.nhdr");
    const TissueSurface skull = extractBoneSurface(ct, {1300.0});
    const TissueSurface skin = extractSkinSurface(ct, {600.0});
    checkClosedManifold(skull.mesh);
    checkClosedManifold(skin.mesh);
    CHECK(likeness::testing::meshComponentCount(skin.mesh) == 1);
    INFO("bone components " << skull.cleanup.components << ", kept " << skull.cleanup.kept);
    checkBox(skull.mesh, Vec3(0, 0, 0), Vec3(1000, 1000, 1000));
    checkBox(skin.mesh, Vec3(0, 0, 0), Vec3(1000, 1000, 1000));
    const double outside = shareOutside(skull.mesh, skin.mesh, 20000);
    INFO("skull vertices outside the skin: " << 100.0 * outside << " %");
    CHECK(outside <= 0.01);
}

TEST_CASE("the CGAL skull (skull_2.9.inr) segments to one closed skull", "[volume][data][slow]") {
    const char* path = std::getenv("LIKENESS_CGAL_SKULL");
    if (!path || !std::filesystem::exists(path)) {
        WARN("LIKENESS_CGAL_SKULL not set or missing: skipping the CGAL skull");
        return;
    }
    const Volume ct = readInr(path);
    const TissueSurface skull = extractBoneSurface(ct, {2.9});
    checkClosedManifold(skull.mesh);
    checkBox(skull.mesh, Vec3(0, 0, 0), Vec3(1000, 1000, 1000));
}

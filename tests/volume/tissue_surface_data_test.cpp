// Segmentation of real CT heads read in place from the shared data (and the CGAL skull when
// LIKENESS_CGAL_SKULL names skull_2.9.inr): closed manifold skull and skin surfaces of plausible size,
// with the skin enclosing the skull.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "mesh/mesh_topology.h"
#include "raycast/ray_scene.h"
#include "shared_data.h"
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

struct Enclosure {
    std::size_t tested = 0;
    std::vector<double> outsideK;  // slice index (k) of every tested skull vertex not inside the skin
    double share() const { return static_cast<double>(outsideK.size()) / static_cast<double>(tested); }
};

// Up to `samples` evenly spread skull vertices tested against the skin. Vertices within half a
// voxel of the scan's faces are left out: where the scan cuts the head, both surfaces are capped on
// the same plane and "inside" is undefined there.
Enclosure enclosure(const Volume& ct, const mesh::TriangleMesh& skull, const mesh::TriangleMesh& skin,
                    std::size_t samples) {
    const raycast::RayScene scene(skin);
    const std::size_t step = std::max<std::size_t>(1, skull.vertexCount() / samples);
    const Vec3 last = (ct.dims() - Vec3i::Ones()).cast<double>();
    Enclosure e;
    for (std::size_t v = 0; v < skull.vertexCount(); v += step) {
        const Vec3 ijk = ct.worldToIndex(skull.positions[v]);
        if ((ijk.array() < 0.5).any() || (ijk.array() > last.array() - 0.5).any()) continue;
        ++e.tested;
        if (!scene.isInside(skull.positions[v])) e.outsideK.push_back(ijk.z());
    }
    return e;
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

TEST_CASE("headsq: skull and skin, the skin enclosing the skull", "[volume][shared][slow]") {
    const std::string data = likeness::testing::sharedDataRoot().string();
    const Volume ct = readNrrd(data + "/headsq/quarter.nhdr");
    const TissueSurface skull = extractBoneSurface(ct, {1150.0});
    const TissueSurface skin = extractSkinSurface(ct, {500.0});
    checkClosedManifold(skull.mesh);
    checkClosedManifold(skin.mesh);
    CHECK(likeness::testing::meshComponentCount(skin.mesh) == 1);
    // Measured: skull 149.1 x 168.6 x 138.0 mm, skin 187.9 x 184.7 x 138.0 mm (both cut by the scan's
    // 93 x 1.5 mm height).
    checkBox(skull.mesh, Vec3(147.0, 166.5, 137.5), Vec3(151.5, 171.0, 138.5));
    checkBox(skin.mesh, Vec3(185.5, 182.5, 137.5), Vec3(190.5, 187.0, 138.5));
    const Enclosure e = enclosure(ct, skull.mesh, skin.mesh, 20000);
    INFO("skull vertices outside the skin: " << e.outsideK.size() << " of " << e.tested);
    CHECK(e.tested > 15000u);
    CHECK(e.outsideK.empty());  // measured: 0 of 19941
}

TEST_CASE("cthead: the skin is the head's, not the wrapping sheet, and encloses the skull", "[volume][shared][slow]") {
    const std::string data = likeness::testing::sharedDataRoot().string();
    const Volume ct = readNrrd(data + "/cthead/CThead.nhdr");
    const TissueSurface skull = extractBoneSurface(ct, {1300.0});
    const TissueSurface skin = extractSkinSurface(ct, {600.0});
    checkClosedManifold(skull.mesh);
    checkClosedManifold(skin.mesh);
    CHECK(likeness::testing::meshComponentCount(skin.mesh) == 1);
    INFO("bone components " << skull.cleanup.components << ", kept " << skull.cleanup.kept);
    // Measured: skull 152.4 x 210.1 x 218.0 mm (vertex to C-spine), skin 170.4 x 226.2 x 221.0 mm (seen in
    // snapshots: the head's skin with ears and nose, no wrapping sheet).
    checkBox(skull.mesh, Vec3(150.0, 207.5, 216.0), Vec3(155.0, 212.5, 220.0));
    checkBox(skin.mesh, Vec3(168.0, 223.5, 219.0), Vec3(173.0, 229.0, 223.0));
    // Measured: 270 of 20383 sampled skull vertices (1.3 %) lie outside the skin, all in slices 44..82:
    // teeth and dental-metal streaks at the occlusal plane (slices 74..82) and bone exposed in the ear
    // canals (slices 44..61). Tolerance: 2 % in all, none above slice 40 (vault) or below 85 (neck).
    const Enclosure e = enclosure(ct, skull.mesh, skin.mesh, 20000);
    INFO("skull vertices outside the skin: " << e.outsideK.size() << " of " << e.tested);
    CHECK(e.tested > 15000u);
    CHECK(e.share() <= 0.02);
    for (double k : e.outsideK) {
        INFO("outside at slice " << k);
        CHECK((k >= 40.0 && k <= 85.0));
    }
}

TEST_CASE("the CGAL skull (skull_2.9.inr) segments to one closed skull", "[volume][data][slow]") {
    const char* path = std::getenv("LIKENESS_CGAL_SKULL");
    if (!path || !std::filesystem::exists(path)) {
        WARN("LIKENESS_CGAL_SKULL not set or missing: skipping the CGAL skull");
        SUCCEED("skipped");  // a skip, not a test without assertions
        return;
    }
    const Volume ct = readInr(path);
    const TissueSurface skull = extractBoneSurface(ct, {2.9});
    checkClosedManifold(skull.mesh);
    // Measured: 149.8 x 197.2 x 219.0 mm, 114816 faces.
    checkBox(skull.mesh, Vec3(147.5, 195.0, 217.0), Vec3(152.0, 199.5, 221.0));
}

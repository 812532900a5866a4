#include <catch2/catch.hpp>

#include "mesh/mesh_topology.h"
#include "shared_data.h"
#include "test_volumes.h"
#include "volume/extract_isosurface.h"
#include "volume/nrrd_reader.h"
#include "volume/voxel_mask.h"

using namespace likeness;
using namespace likeness::volume;
using likeness::testing::ball;
using likeness::testing::sampledVolume;

TEST_CASE("thresholding and the largest 26-connected component", "[volume][mask]") {
    // A big ball, a small ball, and a voxel touching the big one only at a corner (26- but not 6-connected).
    auto f = [](const Vec3& p) {
        return std::max(9.0 - (p - Vec3(-8, 0, 0)).norm(), 4.0 - (p - Vec3(12, 0, 0)).norm());
    };
    Volume v = sampledVolume(Vec3i(40, 24, 24), Vec3::Ones(), f);
    VoxelMask mask = thresholdMask(v, 0.0f);
    const std::size_t before = mask.count();
    const std::size_t kept = keepLargestComponent(mask);
    CHECK(kept == mask.count());
    CHECK(kept < before);
    CHECK(kept == Approx(4.0 / 3.0 * M_PI * 729.0).epsilon(0.05));
    CHECK(mask.inside[v.index(11, 11, 11)] == 1);  // near (-8, 0, 0)
    CHECK(mask.inside[v.index(31, 11, 11)] == 0);  // the small ball's centre

    VoxelMask corner{Vec3i(3, 3, 3), std::vector<std::uint8_t>(27, 0)};
    corner.inside[0] = corner.inside[1] = 1;  // (0,0,0), (1,0,0)
    corner.inside[2 + 3 * 1 + 9 * 1] = 1;     // (2,1,1): touches (1,0,0) at a corner
    corner.inside[26] = 0;
    CHECK(keepLargestComponent(corner) == 3);
    VoxelMask none{Vec3i(2, 2, 2), std::vector<std::uint8_t>(8, 0)};
    CHECK(keepLargestComponent(none) == 0);

    const Volume masked = applyMask(v, mask, -100.0f);
    const mesh::TriangleMesh m = extractIsosurface(masked, {0.0});
    CHECK(likeness::testing::meshComponentCount(m) == 1);
    CHECK(mesh::countEdges(m).boundaryEdges == 0);
    CHECK(thresholdMask(v, 0.0f, 3.0f).count() < before);
}

TEST_CASE("the headsq bone surface has a head-sized bounding box", "[volume][mask][shared]") {
    const std::string data = likeness::testing::sharedDataRoot().string();
    const Volume ct = readNrrd(data + "/headsq/quarter.nhdr");
    const float bone = 1150.0f;  // README / VTK Medical examples: bone above ~1150
    VoxelMask mask = thresholdMask(ct, bone);
    const std::size_t all = mask.count();
    const std::size_t kept = keepLargestComponent(mask);
    const mesh::TriangleMesh skull = extractIsosurface(applyMask(ct, mask, 0.0f), {bone, true});
    const mesh::AxisBox box = skull.bounds();
    INFO("bone voxels " << all << ", largest component " << kept << ", " << skull.faceCount() << " faces, box "
                        << box.size().transpose() << " mm");
    const mesh::EdgeCounts e = mesh::countEdges(skull);
    CHECK(e.boundaryEdges == 0);  // capped where the skull leaves the scan (top of the vault, neck)
    CHECK(e.nonManifoldEdges == 0);
    CHECK(e.inconsistentEdges == 0);
    CHECK(skull.signedVolume() > 0.0);
    for (int a = 0; a < 3; ++a) {
        CHECK(box.size()[a] > 100.0);
        CHECK(box.size()[a] < 250.0);
    }
    // Measured: 34295 bone voxels, 34209 in the largest component, 239296 faces, box 146.3 (left-right)
    // x 165.7 (antero-posterior) x 138.0 mm (the whole 93 x 1.5 mm scan height: the skull leaves the
    // scan at both ends and is capped there).
    CHECK(kept == 34209u);
    CHECK((box.size() - Vec3(146.3, 165.7, 138.0)).cwiseAbs().maxCoeff() < 0.5);
}

#include <catch2/catch.hpp>

#include <queue>
#include <random>

#include "mesh/mesh_topology.h"
#include "test_volumes.h"
#include "volume/mask_cleanup.h"
#include "volume/mask_components.h"
#include "volume/mask_morphology.h"
#include "volume/tissue_surface.h"

using namespace likeness;
using namespace likeness::volume;
using likeness::testing::sampledVolume;

namespace {

VoxelMask boxMask(const Vec3i& dims, const Vec3i& lo, const Vec3i& hi) {  // inside: lo <= ijk < hi
    VoxelMask m{dims, std::vector<std::uint8_t>(static_cast<std::size_t>(dims.prod()), 0)};
    for (int k = lo.z(); k < hi.z(); ++k)
        for (int j = lo.y(); j < hi.y(); ++j)
            for (int i = lo.x(); i < hi.x(); ++i)
                m.inside[(static_cast<std::size_t>(k) * dims.y() + j) * dims.x() + i] = 1;
    return m;
}

// Component count by a plain 26-neighbour flood fill, voxel by voxel.
std::size_t bruteForceComponents(const VoxelMask& m, std::vector<std::size_t>& sizes) {
    const int nx = m.dims.x(), ny = m.dims.y(), nz = m.dims.z();
    std::vector<int> seen(m.inside.size(), 0);
    for (std::size_t s = 0; s < m.inside.size(); ++s) {
        if (!m.inside[s] || seen[s]) continue;
        std::size_t size = 0;
        std::queue<std::size_t> q;
        q.push(s);
        seen[s] = 1;
        while (!q.empty()) {
            const std::size_t v = q.front();
            q.pop();
            ++size;
            const int i = static_cast<int>(v % nx), j = static_cast<int>(v / nx % ny),
                      k = static_cast<int>(v / nx / ny);
            for (int c = -1; c <= 1; ++c)
                for (int b = -1; b <= 1; ++b)
                    for (int a = -1; a <= 1; ++a) {
                        const int x = i + a, y = j + b, z = k + c;
                        if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) continue;
                        const std::size_t r = (static_cast<std::size_t>(z) * ny + y) * nx + x;
                        if (m.inside[r] && !seen[r]) {
                            seen[r] = 1;
                            q.push(r);
                        }
                    }
        }
        sizes.push_back(size);
    }
    return sizes.size();
}

}  // namespace

TEST_CASE("run-based components agree with a voxel flood fill", "[volume][mask]") {
    std::mt19937 rng(42);
    for (double density : {0.05, 0.2, 0.35, 0.6}) {
        VoxelMask m{Vec3i(23, 17, 11), std::vector<std::uint8_t>(23 * 17 * 11)};
        std::bernoulli_distribution in(density);
        for (auto& v : m.inside) v = in(rng);
        std::vector<std::size_t> expected;
        bruteForceComponents(m, expected);  // numbered by first voxel, as labelComponents promises
        const MaskComponents c = labelComponents(m);
        CHECK(c.sizes == expected);
        CHECK(countInComponents(c, m) == expected);
    }
}

TEST_CASE("cuboid erosion and dilation have the physical size asked for", "[volume][mask]") {
    CHECK(cuboidHalfWidths(Vec3(0.5, 1.0, 2.0), 2.0) == Vec3i(4, 2, 1));
    const VoxelMask cube = boxMask(Vec3i(20, 20, 20), Vec3i(5, 5, 5), Vec3i(15, 15, 15));
    const VoxelMask eroded = erodeMask(cube, Vec3i(2, 1, 3));
    CHECK(eroded.inside == boxMask(Vec3i(20, 20, 20), Vec3i(7, 6, 8), Vec3i(13, 14, 12)).inside);
    CHECK(dilateMask(eroded, Vec3i(2, 1, 3)).inside == cube.inside);  // opening a box gives it back
    const VoxelMask dot = boxMask(Vec3i(9, 9, 9), Vec3i(4, 4, 4), Vec3i(5, 5, 5));
    CHECK(dilateMask(dot, Vec3i(1, 2, 3)).count() == 3u * 5u * 7u);
    // The ball versions against brute force: a voxel survives erosion by r iff no outside voxel (nor the
    // layer beyond the border) is within r mm; anisotropic spacing.
    std::mt19937 rng(5);
    VoxelMask noisy{Vec3i(14, 12, 9), std::vector<std::uint8_t>(14 * 12 * 9)};
    std::bernoulli_distribution in(0.9);
    for (auto& v : noisy.inside) v = in(rng);
    const Vec3 sp(0.7, 1.0, 1.6);
    const double r = 2.1;
    const VoxelMask e = erodeBall(noisy, sp, r), d = dilateBall(noisy, sp, r);
    auto near = [&](int i, int j, int k, bool wantInside) {
        for (int c = -1; c <= noisy.dims.z(); ++c)
            for (int b = -1; b <= noisy.dims.y(); ++b)
                for (int a = -1; a <= noisy.dims.x(); ++a) {
                    const bool beyond =
                        a < 0 || b < 0 || c < 0 || a >= noisy.dims.x() || b >= noisy.dims.y() || c >= noisy.dims.z();
                    const bool value = !beyond && noisy.inside[(static_cast<std::size_t>(c) * 12 + b) * 14 + a];
                    if (value != wantInside || (beyond && wantInside)) continue;
                    if (Vec3(a - i, b - j, c - k).cwiseProduct(sp).norm() <= r) return true;
                }
        return false;
    };
    int erodeMismatch = 0, dilateMismatch = 0;
    for (int k = 0; k < 9; ++k)
        for (int j = 0; j < 12; ++j)
            for (int i = 0; i < 14; ++i) {
                const std::size_t q = (static_cast<std::size_t>(k) * 12 + j) * 14 + i;
                erodeMismatch += e.inside[q] != !near(i, j, k, false);
                dilateMismatch += d.inside[q] != near(i, j, k, true);
            }
    CHECK(erodeMismatch == 0);
    CHECK(dilateMismatch == 0);
    // The grid border counts as outside: a full mask erodes from its faces.
    const VoxelMask full = boxMask(Vec3i(6, 6, 6), Vec3i(0, 0, 0), Vec3i(6, 6, 6));
    CHECK(erodeMask(full, Vec3i(1, 1, 1)).count() == 64u);
}

TEST_CASE("hole filling closes cavities but not what opens to the outside", "[volume][mask]") {
    VoxelMask shell = boxMask(Vec3i(12, 12, 12), Vec3i(2, 2, 2), Vec3i(10, 10, 10));
    const VoxelMask cavity = boxMask(Vec3i(12, 12, 12), Vec3i(4, 4, 4), Vec3i(8, 8, 8));
    for (std::size_t q = 0; q < shell.inside.size(); ++q) shell.inside[q] &= !cavity.inside[q];
    VoxelMask filled = shell;
    CHECK(fillHoles(filled) == 64u);
    CHECK(filled.count() == 512u);
    // A tube along k through the box: open in 3D, closed in every k-slice it crosses.
    VoxelMask tube = boxMask(Vec3i(12, 12, 12), Vec3i(2, 2, 2), Vec3i(10, 10, 10));
    const VoxelMask hole = boxMask(Vec3i(12, 12, 12), Vec3i(5, 5, 0), Vec3i(7, 7, 12));
    for (std::size_t q = 0; q < tube.inside.size(); ++q) tube.inside[q] &= !hole.inside[q];
    VoxelMask t3 = tube;
    CHECK(fillHoles(t3) == 0u);
    CHECK(fillSliceHoles(t3) == 8u * 4u);
}

TEST_CASE("bone cleanup keeps thick components and drops a table plate and fragments", "[volume][mask]") {
    // Cranium (ball r 20), mandible (ball r 10, apart), a 2 mm plate bigger than the mandible, a fragment.
    auto f = [](const Vec3& p) {
        const double cranium = 20.0 - (p - Vec3(0, 0, 8)).norm();
        const double mandible = 10.0 - (p - Vec3(0, 0, -24)).norm();
        const double plate = std::min(1.0 - std::abs(p.y() + 28.0), 30.0 - std::max(std::abs(p.x()), std::abs(p.z())));
        const double fragment = 1.5 - (p - Vec3(25, 20, 20)).norm();
        return std::max({cranium, mandible, plate, fragment});
    };
    const Volume v = sampledVolume(Vec3i(70, 64, 70), Vec3::Ones(), f);
    VoxelMask m = thresholdMask(v, 0.0f);
    const std::size_t plateVoxels =
        thresholdMask(sampledVolume(Vec3i(70, 64, 70), Vec3::Ones(),
                                    [](const Vec3& p) {
                                        return std::min(1.0 - std::abs(p.y() + 28.0),
                                                        30.0 - std::max(std::abs(p.x()), std::abs(p.z())));
                                    }),
                      0.0f)
            .count();
    const CleanupReport r = cleanBoneMask(m, v.spacing());
    CHECK(r.components == 4u);
    CHECK(r.kept == 2u);
    CHECK(plateVoxels > 4200u);                 // larger than the mandible (~4190 voxels): size alone would keep it
    CHECK(m.inside[v.index(34, 31, 42)] == 1);  // cranium centre (0, 0, 8)
    CHECK(m.inside[v.index(34, 31, 10)] == 1);  // mandible centre (0, 0, -24)
    CHECK(m.inside[v.index(34, 3, 34)] == 0);   // the plate at y = -28
}

TEST_CASE("skin cleanup cuts a touching sheet off the head and fills its cavities", "[volume][mask]") {
    // Head: ball r 20 with an air cavity r 6, wrapped in a closed 1.5 mm sheet (a spherical shell around
    // (-2, 0, 0)) that touches the head at x = +20.
    auto head = [](const Vec3& p) { return std::min(20.0 - p.norm(), (p - Vec3(0, 5, 0)).norm() - 6.0); };
    auto f = [&](const Vec3& p) {
        const double sheet = 0.75 - std::abs((p - Vec3(-2.0, 0, 0)).norm() - 22.5);
        return std::max(head(p), sheet);
    };
    const Volume v = sampledVolume(Vec3i(56, 56, 56), Vec3::Ones(), f);
    VoxelMask m = thresholdMask(v, 0.0f);
    const MaskComponents before = labelComponents(m);
    CHECK(before.sizes.size() == 1u);  // the sheet touches the head at x = +20
    const CleanupReport r = cleanSkinMask(m, v.spacing());
    CHECK(r.filled > 800u);  // the cavity, 4/3 pi 6^3 ~ 905 voxels
    const VoxelMask ball = thresholdMask(
        sampledVolume(Vec3i(56, 56, 56), Vec3::Ones(), [](const Vec3& p) { return 20.0 - p.norm(); }), 0.0f);
    std::size_t extra = 0, missing = 0;
    for (std::size_t q = 0; q < m.inside.size(); ++q) {
        extra += m.inside[q] && !ball.inside[q];
        missing += !m.inside[q] && ball.inside[q];
    }
    INFO("extra " << extra << ", missing " << missing << " of " << ball.count());
    CHECK(missing < ball.count() / 100);
    // What is left of the sheet lies on the skin, within the 1 mm restore margin (and half a voxel); the rest (~10^4
    // voxels, up to 25 mm from the centre) is gone.
    std::size_t far = 0;
    for (int k = 0; k < v.nz(); ++k)
        for (int j = 0; j < v.ny(); ++j)
            for (int i = 0; i < v.nx(); ++i)
                far += m.inside[v.index(i, j, k)] && v.indexToWorld(Vec3(i, j, k)).norm() > 22.0;
    CHECK(far == 0u);
    CHECK(extra < 2000u);
    const TissueSurface s = extractSkinSurface(v, {0.0});
    CHECK(likeness::testing::meshComponentCount(s.mesh) == 1);
    CHECK(mesh::countEdges(s.mesh).boundaryEdges == 0);
    CHECK(s.mesh.bounds().size().maxCoeff() < 42.5);
}

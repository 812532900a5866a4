#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "mesh/mesh_topology.h"
#include "test_volumes.h"
#include "volume/extract_isosurface.h"

using namespace likeness;
using namespace likeness::volume;
using likeness::testing::ball;
using likeness::testing::meshComponentCount;
using likeness::testing::sampledVolume;

namespace {

void requireClosedManifold(const mesh::TriangleMesh& m) {
    REQUIRE(m.faceCount() > 0);
    m.validate("isosurface");
    const mesh::EdgeCounts e = mesh::countEdges(m);
    CHECK(e.boundaryEdges == 0);
    CHECK(e.nonManifoldEdges == 0);
    CHECK(e.inconsistentEdges == 0);
}

}  // namespace

TEST_CASE("a sampled sphere gives a closed outward mesh with the sphere's area and volume", "[volume][isosurface]") {
    const double r = 30.0;
    const double area = 4.0 * M_PI * r * r;
    const double vol = 4.0 / 3.0 * M_PI * r * r * r;
    const Vec3 centre(0.37, -0.21, 0.13);  // off the grid's symmetry
    struct Case {
        Vec3i dims;
        Vec3 spacing;
    };
    for (const Case& c : {Case{Vec3i(80, 80, 80), Vec3(1, 1, 1)}, Case{Vec3i(80, 80, 40), Vec3(1, 1, 2)},
                          Case{Vec3i(48, 64, 72), Vec3(1.5, 1.1, 0.9)}}) {
        const Volume v = sampledVolume(c.dims, c.spacing, ball(r, centre));
        const mesh::TriangleMesh m = extractIsosurface(v, {});
        INFO("spacing " << c.spacing.transpose() << ": " << m.faceCount() << " faces, area error "
                        << (m.area() / area - 1) * 100 << " %, volume error " << (m.signedVolume() / vol - 1) * 100
                        << " %");
        requireClosedManifold(m);
        CHECK(meshComponentCount(m) == 1);
        CHECK(std::abs(m.area() / area - 1.0) < 0.01);
        CHECK(m.signedVolume() > 0.0);
        CHECK(std::abs(m.signedVolume() / vol - 1.0) < 0.01);
        const mesh::AxisBox box = m.bounds();
        CHECK((box.min - (centre - Vec3::Constant(r))).cwiseAbs().maxCoeff() < 0.5);
        CHECK((box.max - (centre + Vec3::Constant(r))).cwiseAbs().maxCoeff() < 0.5);
        // Euler characteristic 2: a sphere.
        const auto edges = static_cast<long long>(mesh::countEdges(m).edges);
        CHECK(static_cast<long long>(m.vertexCount()) - edges + static_cast<long long>(m.faceCount()) == 2);
        // Vertices lie on the sphere to within linear-interpolation error.
        double worst = 0.0;
        for (const Vec3& p : m.positions) worst = std::max(worst, std::abs((p - centre).norm() - r));
        CHECK(worst < 0.1 * c.spacing.maxCoeff());
    }
}

TEST_CASE("normals point toward lower values: an inverted field gives negative volume", "[volume][isosurface]") {
    const Volume v = sampledVolume(Vec3i(30, 30, 30), Vec3::Ones(), [](const Vec3& p) { return p.norm() - 10.0; });
    const mesh::TriangleMesh m = extractIsosurface(v, {});
    requireClosedManifold(m);  // {|p| >= 10} is inside: the sphere is a cavity, oriented inward
    CHECK(m.signedVolume() < 0.0);
}

TEST_CASE("a mirrored direction matrix keeps the surface outward", "[volume][isosurface]") {
    Volume v = sampledVolume(Vec3i(30, 30, 30), Vec3::Ones(), ball(10.0));
    Mat3 mirror = Mat3::Identity();
    mirror(0, 0) = -1.0;
    v.setDirection(mirror);
    v.setOrigin(Vec3(14.5, -14.5, -14.5));
    const mesh::TriangleMesh m = extractIsosurface(v, {0.0, false, true});
    requireClosedManifold(m);
    CHECK(m.signedVolume() == Approx(4.0 / 3.0 * M_PI * 1000.0).epsilon(0.02));
    REQUIRE(m.normals.size() == m.vertexCount());
    for (std::size_t i = 0; i < m.vertexCount(); i += 17) CHECK(m.normals[i].dot(m.positions[i].normalized()) > 0.9);
}

TEST_CASE("separate pieces and a torus have the right component count and genus", "[volume][isosurface]") {
    SECTION("two spheres") {
        auto f = [](const Vec3& p) {
            return std::max(8.0 - (p - Vec3(-12, 0, 0)).norm(), 6.0 - (p - Vec3(13, 1, 0)).norm());
        };
        const mesh::TriangleMesh m = extractIsosurface(sampledVolume(Vec3i(60, 30, 30), Vec3::Ones(), f), {});
        requireClosedManifold(m);
        CHECK(meshComponentCount(m) == 2);
    }
    SECTION("torus") {
        const double R = 20.0, a = 6.0;
        auto f = [=](const Vec3& p) { return a - Vec3(Vec2(p.x(), p.y()).norm() - R, p.z(), 0).norm(); };
        const mesh::TriangleMesh m = extractIsosurface(sampledVolume(Vec3i(60, 60, 20), Vec3(1, 1, 1), f), {});
        requireClosedManifold(m);
        CHECK(meshComponentCount(m) == 1);
        const auto edges = static_cast<long long>(mesh::countEdges(m).edges);
        CHECK(static_cast<long long>(m.vertexCount()) - edges + static_cast<long long>(m.faceCount()) == 0);
        CHECK(m.signedVolume() == Approx(2.0 * M_PI * M_PI * R * a * a).epsilon(0.02));
    }
}

TEST_CASE("a level set cut by the grid is open there unless closeBorders caps it", "[volume][isosurface]") {
    const Volume v = sampledVolume(Vec3i(20, 20, 20), Vec3::Ones(), ball(12.0));  // pokes through every face
    const mesh::TriangleMesh open = extractIsosurface(v, {});
    CHECK(mesh::countEdges(open).boundaryEdges > 0);
    CHECK(mesh::countEdges(open).nonManifoldEdges == 0);
    CHECK(mesh::countEdges(open).inconsistentEdges == 0);
    const mesh::TriangleMesh closed = extractIsosurface(v, {0.0, true, false});
    requireClosedManifold(closed);
    CHECK(closed.signedVolume() > 0.0);
    const mesh::AxisBox box = closed.bounds();
    CHECK((box.max - Vec3::Constant(9.5)).cwiseAbs().maxCoeff() < 1e-3);  // capped at the outer voxel centres
}

TEST_CASE("degenerate inputs give an empty mesh", "[volume][isosurface]") {
    CHECK(extractIsosurface(Volume(), {}).faceCount() == 0);
    CHECK(extractIsosurface(Volume(Vec3i(10, 10, 1)), {-1.0}).faceCount() == 0);
    CHECK(extractIsosurface(Volume(Vec3i(10, 10, 10)), {-1.0}).faceCount() == 0);  // all inside
    CHECK(extractIsosurface(Volume(Vec3i(10, 10, 10)), {1.0}).faceCount() == 0);   // all outside
}

TEST_CASE("voxels exactly at the iso value and NaN voxels keep the mesh manifold", "[volume][isosurface]") {
    Volume v = sampledVolume(Vec3i(24, 24, 24), Vec3::Ones(),
                             [](const Vec3& p) { return std::round(9.0 - p.norm()); });  // many voxels == 0
    v.at(12, 12, 2) = std::nanf("");
    const mesh::TriangleMesh m = extractIsosurface(v, {});
    const mesh::EdgeCounts e = mesh::countEdges(m);
    CHECK(e.boundaryEdges == 0);
    CHECK(e.nonManifoldEdges == 0);
    CHECK(e.inconsistentEdges == 0);
    for (const Vec3& p : m.positions) CHECK(std::isfinite(p.x()));
}

// Timing on a CT-sized grid; hidden, run with `likeness_volume_tests "[.timing]" -s`.
TEST_CASE("512x512x300 extraction time", "[.timing]") {
    const Vec3i dims(512, 512, 300);
    Volume v(dims);
    // A bumpy 8 mm shell of radius ~200: a skull-like surface area on a 512^2 x 300 grid.
    for (int k = 0; k < dims.z(); ++k)
        for (int j = 0; j < dims.y(); ++j)
            for (int i = 0; i < dims.x(); ++i) {
                const Vec3 p(i - 255.5, j - 255.5, (k - 149.5) * 1.6);
                const double r =
                    p.norm() + 3.0 * std::sin(p.x() * 0.1) * std::sin(p.y() * 0.13) * std::sin(p.z() * 0.07);
                v.at(i, j, k) = static_cast<float>(1000.0 + 100.0 * (8.0 - std::abs(r - 200.0)));
            }
    const auto t0 = std::chrono::steady_clock::now();
    const mesh::TriangleMesh m = extractIsosurface(v, {1000.0});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    WARN("512x512x300 -> " << m.vertexCount() << " vertices, " << m.faceCount() << " faces in " << s << " s");
    const mesh::EdgeCounts e = mesh::countEdges(m);
    CHECK(e.nonManifoldEdges == 0);
    CHECK(e.inconsistentEdges == 0);
}

TEST_CASE("a mask restricts the surface exactly as a masked copy of the volume does", "[volume][isosurface]") {
    // Two touching balls; the mask keeps one of them and fills a cavity in it.
    auto f = [](const Vec3& p) {
        return std::max({std::min(7.0 - (p - Vec3(-5, 0, 0)).norm(), (p - Vec3(-5, 0, 0)).norm() - 2.0),
                         6.0 - (p - Vec3(7, 0, 0)).norm()});
    };
    const Volume v = sampledVolume(Vec3i(30, 18, 17), Vec3(1.0, 1.1, 0.9), f);
    VoxelMask mask{v.dims(), std::vector<std::uint8_t>(v.voxelCount(), 0)};
    for (int k = 0; k < v.nz(); ++k)
        for (int j = 0; j < v.ny(); ++j)
            for (int i = 0; i < v.nx(); ++i)
                mask.inside[v.index(i, j, k)] = (v.indexToWorld(Vec3(i, j, k)) - Vec3(-5, 0, 0)).norm() <= 7.0;
    Volume pushed = v;  // the same rule written out: in the mask >= 0.5, outside <= -0.5
    for (std::size_t q = 0; q < v.voxelCount(); ++q)
        pushed.voxels()[q] = mask.inside[q] ? std::max(v.voxels()[q], 0.5f) : std::min(v.voxels()[q], -0.5f);
    IsosurfaceOptions o;
    o.closeBorders = true;
    const mesh::TriangleMesh expected = extractIsosurface(pushed, o);
    o.mask = &mask;
    o.maskMargin = 0.5f;
    const mesh::TriangleMesh m = extractIsosurface(v, o);
    CHECK(m.faces == expected.faces);
    CHECK(m.positions == expected.positions);
    CHECK(meshComponentCount(m) == 1);  // one ball, cavity filled
    CHECK(m.signedVolume() == Approx(4.0 / 3.0 * M_PI * 343.0).epsilon(0.05));
}

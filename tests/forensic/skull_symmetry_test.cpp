// The mid-sagittal plane by reflective symmetry (fitSymmetryPlane): recovered on a synthetic mirror-symmetric
// skull-sized shape after a known shift and pitch, moved with the skull and its frame, mirrored with the skull
// (the fit is equivariant under a reflection), refused where too few vertices pair up; and, expected to fail, not
// found from a frame turned off the plane.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "core/error.h"
#include "forensic/skull_symmetry.h"
#include "mesh/mesh_reader.h"
#include "mesh/test_meshes.h"
#include "shared_data.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

// A closed skull-sized blob (an ellipsoid 140 × 180 × 200 mm with a dozen random bumps), mirror-symmetric
// through x = 0 when `symmetric`: the bumps are drawn on one half and mirrored (the icosphere's vertices are
// themselves mirror pairs).
mesh::TriangleMesh blob(bool symmetric, unsigned seed = 11) {
    mesh::TriangleMesh m = mesh::test::icosphere(4, 1.0);
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> amplitude(0.04, 0.15);
    std::vector<std::pair<Vec3, double>> bumps;
    for (int k = 0; k < 12; ++k) {
        const Vec3 c = Vec3(g(rng), g(rng), g(rng)).normalized();
        bumps.push_back({c, amplitude(rng)});
    }
    for (Vec3& p : m.positions) {
        const Vec3 d = symmetric ? Vec3(std::abs(p.x()), p.y(), p.z()) : p;
        double r = 1.0;
        for (const auto& [c, a] : bumps) r += a * std::exp(-(d - c).squaredNorm() / (2.0 * 0.3 * 0.3));
        p = r * Vec3(70.0 * p.x(), 90.0 * p.y(), 100.0 * p.z());
    }
    return m;
}

mesh::TriangleMesh moved(mesh::TriangleMesh m, const Mat3& R, const Vec3& t) {
    for (Vec3& p : m.positions) p = R * p + t;
    return m;
}

double degreesBetween(const Vec3& a, const Vec3& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

TEST_CASE("The symmetry plane of a mirror-symmetric shape shifted and pitched by a known motion is the moved plane",
          "[symmetry]") {
    // A motion that keeps the plane's orientation: a turn about the left-right axis (the pitch the Frankfurt
    // estimate then levels) and a shift; the plane x = 0 goes to x = 12.
    const Mat3 R = Eigen::AngleAxisd(10.0 * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix();
    const Vec3 t(12.0, -7.0, 25.0);
    const SkullModel skull(moved(blob(true), R, t));
    const SymmetryPlane plane = fitSymmetryPlane(skull, AnatomicalFrame{});
    std::printf("symmetry: normal off by %.2e deg, offset by %.2e mm, RMS %.2e mm\n",
                degreesBetween(plane.normal, Vec3::UnitX()), plane.offsetMm - t.x(), plane.rmsMm);
    CHECK(degreesBetween(plane.normal, Vec3::UnitX()) < 1e-6);
    CHECK(std::abs(plane.offsetMm - t.x()) < 1e-6);
    CHECK(plane.rmsMm < 1e-6);  // every reflected vertex lands on the shape
    // The frame is re-based on the plane: x = 0 there, the normal its x axis, the pitch of the input kept.
    CHECK(std::abs(plane.frame.toLocal(t).x()) < 1e-6);
    CHECK((plane.frame.rotation.row(0).transpose() - plane.normal).norm() < 1e-12);
    CHECK((plane.frame.rotation * plane.frame.rotation.transpose() - Mat3::Identity()).norm() < 1e-12);
    CHECK((plane.frame.rotation - Mat3::Identity()).norm() < 1e-6);
}

TEST_CASE("The symmetry plane follows a rigid motion of the skull and its frame", "[symmetry]") {
    // Any motion, undone by the initial frame: the same fit, moved (the placement's rigid pre-transform).
    const Mat3 R = Eigen::AngleAxisd(35.0 * M_PI / 180.0, Vec3(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
    const Vec3 t(40.0, -17.0, 25.0);
    const mesh::TriangleMesh shape = blob(false);
    const SymmetryPlane a = fitSymmetryPlane(SkullModel(shape), AnatomicalFrame{});
    const SymmetryPlane b = fitSymmetryPlane(SkullModel(moved(shape, R, t)), {R.transpose(), -R.transpose() * t});
    std::printf("moved: normal off the moved plane by %.2e deg, offset by %.2e mm\n",
                degreesBetween(b.normal, R * a.normal), b.offsetMm - (R * a.normal).dot(t) - a.offsetMm);
    CHECK(degreesBetween(b.normal, R * a.normal) < 1e-6);
    CHECK(std::abs(b.offsetMm - ((R * a.normal).dot(t) + a.offsetMm)) < 1e-6);
    CHECK(std::abs(b.rmsMm - a.rmsMm) < 1e-6);
}

// Known limitation: the reflection ICP pairs each reflected vertex with its closest skull point, which slides
// along the surface, so the fit barely turns: from a frame 5 degrees off a symmetric shape's plane it stays about
// that far off (on the mean skull turned by 2, 5 and 10 degrees it stays 1.6-2.0, 4.3-5.2 and 9.5-10.9 degrees
// off). The placement relies on the frame the user gives (--frame) for the plane's orientation. This test
// states the wanted behaviour and is expected to fail until the fit turns.
TEST_CASE("The symmetry plane of a symmetric shape is found from a frame 5 degrees off", "[symmetry][!shouldfail]") {
    const Mat3 R = Eigen::AngleAxisd(5.0 * M_PI / 180.0, Vec3(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
    const SkullModel skull(moved(blob(true), R, Vec3::Zero()));
    const SymmetryPlane plane = fitSymmetryPlane(skull, AnatomicalFrame{});
    CHECK(degreesBetween(plane.normal, R * Vec3::UnitX()) < 0.5);
}

TEST_CASE("The symmetry plane of a mirrored skull is the mirror of its plane", "[symmetry]") {
    // An asymmetric shape, moved off the axes; its mirror image through the frame's x = 0.
    const Mat3 R = Eigen::AngleAxisd(6.0 * M_PI / 180.0, Vec3(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
    const mesh::TriangleMesh shape = moved(blob(false), R, Vec3(5.0, 2.0, -3.0));
    mesh::TriangleMesh mirrored = shape;
    for (Vec3& p : mirrored.positions) p.x() = -p.x();
    for (auto& f : mirrored.faces) std::swap(f[1], f[2]);  // keep the faces outward
    const SymmetryPlane a = fitSymmetryPlane(SkullModel(shape), AnatomicalFrame{});
    const SymmetryPlane b = fitSymmetryPlane(SkullModel(mirrored), AnatomicalFrame{});
    // n · p = c mirrored is (−nx, ny, nz) · p = c, i.e. (nx, −ny, −nz) · p = −c with the normal towards +x.
    const Vec3 expected(a.normal.x(), -a.normal.y(), -a.normal.z());
    std::printf(
        "mirrored: plane %.3f deg off its skull's frame, the mirror's off the mirrored plane by %.2e deg, "
        "%.2e mm; RMS %.2f and %.2f mm\n",
        degreesBetween(a.normal, Vec3::UnitX()), degreesBetween(b.normal, expected), b.offsetMm + a.offsetMm, a.rmsMm,
        b.rmsMm);
    CHECK(degreesBetween(a.normal, Vec3::UnitX()) > 1.0);  // the case is not trivial
    CHECK(degreesBetween(b.normal, expected) < 1e-6);
    CHECK(std::abs(b.offsetMm + a.offsetMm) < 1e-6);
    CHECK(std::abs(b.rmsMm - a.rmsMm) < 1e-6);
}

TEST_CASE("The symmetry plane of the mean skull mirrored is the mirror of its plane", "[symmetry][shared]") {
    const std::string path = likeness::testing::sharedDataFile("mean-skull-skin/skull.obj");
    const mesh::TriangleMesh skull = mesh::readMesh(path);
    mesh::TriangleMesh mirrored = skull;
    for (Vec3& p : mirrored.positions) p.x() = -p.x();
    for (auto& f : mirrored.faces) std::swap(f[1], f[2]);
    const SymmetryPlane a = fitSymmetryPlane(SkullModel(skull), AnatomicalFrame{});
    const SymmetryPlane b = fitSymmetryPlane(SkullModel(mirrored), AnatomicalFrame{});
    const Vec3 expected(a.normal.x(), -a.normal.y(), -a.normal.z());
    std::printf("mean skull: symmetry RMS %.2f mm; mirrored plane off by %.2e deg, %.2e mm\n", a.rmsMm,
                degreesBetween(b.normal, expected), b.offsetMm + a.offsetMm);
    CHECK(degreesBetween(b.normal, expected) < 1e-6);
    CHECK(std::abs(b.offsetMm + a.offsetMm) < 1e-6);
}

TEST_CASE("The symmetry plane is refused where too few vertices pair up", "[symmetry]") {
    const SkullModel tetra(mesh::test::tetra());  // four vertices: fewer than the ten pairs the fit needs
    CHECK_THROWS_WITH(fitSymmetryPlane(tetra, AnatomicalFrame{}), Catch::Contains("mid-sagittal plane"));
}

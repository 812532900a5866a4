#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include "evaluation/surface_distance.h"
#include "raycast/raycast_fixtures.h"

using namespace likeness;
using namespace likeness::evaluation;

TEST_CASE("surface samples carry the exact area and lie on their triangles", "[forensic][sampling]") {
    mesh::TriangleMesh tri;
    tri.positions = {{0, 0, 0}, {10, 0, 0}, {0, 4, 0}};
    tri.faces = {{0, 1, 2}};
    SurfaceSampleOptions o;
    o.spacing = 1.0;
    const SurfaceSamples s = sampleSurface(tri, o);
    REQUIRE(s.points.size() == 121);  // longest edge sqrt(116) = 10.8 mm: n = 11, 11 x 11 sub-triangles
    CHECK(std::accumulate(s.areas.begin(), s.areas.end(), 0.0) == Approx(20.0));
    for (double a : s.areas) CHECK(a == Approx(20.0 / 121.0));
    Vec3 centroid = Vec3::Zero();
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        const Vec3& p = s.points[i];
        CHECK(p.z() == 0.0);
        CHECK(p.x() / 10.0 + p.y() / 4.0 < 1.0);  // strictly inside
        CHECK(s.normals[i].isApprox(Vec3(0, 0, 1)));
        centroid += s.areas[i] * p;
    }
    // Midpoint quadrature integrates linear functions exactly: the area centroid is the triangle's.
    CHECK((centroid / 20.0 - Vec3(10.0 / 3.0, 4.0 / 3.0, 0.0)).norm() < 1e-12);

    const mesh::TriangleMesh sphere = testing::icosphere(3, 20.0);
    const SurfaceSamples ss = sampleSurface(sphere, o);
    CHECK(std::accumulate(ss.areas.begin(), ss.areas.end(), 0.0) == Approx(sphere.area()).epsilon(1e-12));
    CHECK_THROWS(sampleSurface(sphere, SurfaceSampleOptions{0.0, 16}));
}

TEST_CASE("a sliver is sampled by its area, not its length", "[forensic][sampling]") {
    // 200 mm long, 0.01 mm wide: split by length it took 200 x 200 samples for 1 mm² (a comb of such
    // triangles made eval use gigabytes).
    mesh::TriangleMesh sliver;
    sliver.positions = {{0, 0, 0}, {200, 0, 0}, {0, 0.01, 0}};
    sliver.faces = {{0, 1, 2}};
    const SurfaceSamples s = sampleSurface(sliver, SurfaceSampleOptions{});
    CHECK(s.points.size() == 9);  // n = ceil(sqrt(8 x 1 mm²) / 1 mm) = 3
    CHECK(std::accumulate(s.areas.begin(), s.areas.end(), 0.0) == Approx(1.0).epsilon(1e-12));
    Vec3 centroid = Vec3::Zero();
    for (std::size_t i = 0; i < s.points.size(); ++i) centroid += s.areas[i] * s.points[i];
    CHECK((centroid - Vec3(200.0 / 3.0, 0.01 / 3.0, 0.0)).norm() < 1e-9);
}

TEST_CASE("signed distances follow the reference normal", "[forensic][distance]") {
    // A unit square in the plane z = 0 (normal +z) and points above and below it.
    mesh::TriangleMesh plane;
    plane.positions = {{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}};
    plane.faces = {{0, 1, 2}, {0, 2, 3}};
    const raycast::RayScene scene(plane);
    SurfaceSamples s;
    s.points = {{1, 2, 3}, {-4, 5, -2}};
    s.normals = {{0, 0, 1}, {0, 0, 1}};
    s.areas = {1, 1};
    // The samples are the evaluated surface, the plane the reference: above the plane is outside.
    const std::vector<double> t = signedDistances(s, scene, SignFrom::TargetNormal);
    CHECK(t[0] == Approx(3.0));
    CHECK(t[1] == Approx(-2.0));
    // The samples are the reference (normal +z), the plane the evaluated surface: the plane lies below the
    // first sample (inside) and above the second (outside).
    const std::vector<double> r = signedDistances(s, scene, SignFrom::SampleNormal);
    CHECK(r[0] == Approx(-3.0));
    CHECK(r[1] == Approx(2.0));
}

#include "raycast/ray_scene.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/error.h"
#include "mesh/mesh_topology.h"
#include "raycast_fixtures.h"

using namespace likeness;
using namespace likeness::raycast;
using likeness::testing::BruteHit;

namespace {

// The meshes every comparison runs on, with the box their random queries are drawn from.
struct Case {
    const char* name;
    mesh::TriangleMesh mesh;
};

std::vector<Case> corpus() {
    return {{"icosphere", likeness::testing::icosphere(3, 100.0, Vec3(30.0, -20.0, 55.0))},
            {"soup", likeness::testing::triangleSoup(150, 7u)},
            {"cube", likeness::testing::cube(25.0)}};
}

std::vector<Ray> raysFor(const mesh::TriangleMesh& m, int n, unsigned seed) {
    const mesh::AxisBox box = m.bounds();
    return likeness::testing::randomRays(n, box.min, box.max, seed);
}

std::vector<Vec3> pointsFor(const mesh::TriangleMesh& m, int n, unsigned seed) {
    const mesh::AxisBox box = m.bounds();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> s(-0.5, 1.5);
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i) points.push_back(box.min + Vec3(s(rng), s(rng), s(rng)).cwiseProduct(box.size()));
    return points;
}

// Distances agree to 1e-9 relative (an absolute floor of 1e-12 mm for zero distances).
bool sameDistance(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(b), 1e-3);
}

}  // namespace

TEST_CASE("the test meshes are closed and outward where they should be", "[raycast][fixtures]") {
    for (const Case& c : corpus()) {
        if (std::string(c.name) == "soup") continue;
        INFO(c.name);
        const mesh::EdgeCounts e = mesh::countEdges(c.mesh);
        CHECK(e.boundaryEdges == 0);
        CHECK(e.inconsistentEdges == 0);
        CHECK(c.mesh.signedVolume() > 0.0);
    }
}

TEST_CASE("nearest hits equal a double brute force, misses included", "[raycast][intersect]") {
    for (const Case& c : corpus()) {
        INFO(c.name);
        const RayScene scene(c.mesh);
        REQUIRE(scene.faceCount() == c.mesh.faceCount());
        std::vector<Ray> rays = raysFor(c.mesh, 3000, 11u);
        // A third of the rays get a window that starts or ends inside the box.
        for (std::size_t i = 0; i < rays.size(); i += 3) {
            rays[i].tNear = 0.2 * c.mesh.bounds().size().norm();
            rays[i].tFar = 0.9 * c.mesh.bounds().size().norm();
        }
        int hits = 0, misses = 0, ambiguous = 0;
        for (const Ray& ray : rays) {
            const std::vector<BruteHit> all = likeness::testing::bruteAllHits(c.mesh, ray);
            const Hit h = scene.intersect(ray);
            // Within float precision of an edge or of a second face, either answer is right.
            if (!all.empty() &&
                (all[0].edgeDistance < 1e-5 || (all.size() > 1 && all[1].t - all[0].t < 1e-5 * all[0].t))) {
                ++ambiguous;
                continue;
            }
            REQUIRE(h.hit == !all.empty());
            if (!h.hit) {
                ++misses;
                continue;
            }
            ++hits;
            REQUIRE(h.face == all[0].face);
            REQUIRE(sameDistance(h.distance, all[0].t));
            CHECK((h.barycentric - all[0].barycentric).norm() <= 1e-9);
            CHECK((h.point - (ray.origin + all[0].t * ray.direction)).norm() <= 1e-9 * (1.0 + h.point.norm()));
            const auto& f = c.mesh.faces[h.face];
            const Vec3 n = (c.mesh.positions[f[1]] - c.mesh.positions[f[0]])
                               .cross(c.mesh.positions[f[2]] - c.mesh.positions[f[0]])
                               .normalized();
            CHECK((h.normal - n).norm() <= 1e-12);
        }
        CHECK(hits > 500);
        CHECK(misses > 200);
        CHECK(ambiguous < 10);
    }
}

TEST_CASE("all hits along a ray equal a double brute force", "[raycast][intersectAll]") {
    for (const Case& c : corpus()) {
        INFO(c.name);
        const RayScene scene(c.mesh);
        int multiple = 0;
        for (const Ray& ray : raysFor(c.mesh, 2000, 23u)) {
            const std::vector<BruteHit> expected = likeness::testing::bruteAllHits(c.mesh, ray);
            const std::vector<Hit> got = scene.intersectAll(ray);
            REQUIRE(got.size() == expected.size());
            if (got.size() > 1) ++multiple;
            for (std::size_t i = 0; i < got.size(); ++i) {
                CHECK(got[i].face == expected[i].face);
                CHECK(sameDistance(got[i].distance, expected[i].t));
                if (i > 0) CHECK(got[i - 1].distance <= got[i].distance);
            }
            const Hit nearest = scene.intersect(ray);
            REQUIRE(nearest.hit == !got.empty());
            if (nearest.hit) CHECK(sameDistance(nearest.distance, got[0].distance));
        }
        CHECK(multiple > 150);
    }
}

TEST_CASE("a ray through shared edges and vertices counts each crossing once", "[raycast][intersectAll][edge]") {
    const mesh::TriangleMesh m = likeness::testing::cube(1.0);
    const RayScene scene(m);
    SECTION("through the diagonal edge of the top square, then the bottom square") {
        // The top square (z = 1) is split along the edge from vertex 4 to vertex 7, i.e. x = y.
        for (double s : {-0.7, -0.25, 0.0, 0.3, 0.55}) {
            const Ray ray{Vec3(s, s, 5.0), Vec3(0.0, 0.0, -1.0)};
            const std::vector<Hit> hits = scene.intersectAll(ray);
            REQUIRE(hits.size() == 2);
            CHECK(hits[0].distance == Approx(4.0).epsilon(1e-12));
            CHECK(hits[1].distance == Approx(6.0).epsilon(1e-12));
            CHECK(hits[0].face == 2);  // the lower-index face of the pair sharing the diagonal
            CHECK(scene.isInside(Vec3(s, s, 0.5)));
        }
    }
    SECTION("through two opposite corners") {
        const Ray ray{Vec3(3.0, 3.0, 3.0), Vec3(-1.0, -1.0, -1.0).normalized()};
        const std::vector<Hit> hits = scene.intersectAll(ray);
        REQUIRE(hits.size() == 2);
        CHECK(hits[0].distance == Approx(2.0 * std::sqrt(3.0)).epsilon(1e-12));
        CHECK(hits[1].distance == Approx(4.0 * std::sqrt(3.0)).epsilon(1e-12));
    }
    SECTION("along the edge-adjacent faces of a closed surface the parity is right") {
        CHECK(scene.isInside(Vec3::Zero()));
        CHECK_FALSE(scene.isInside(Vec3(1.5, 0.0, 0.0)));
        CHECK_FALSE(scene.isInside(Vec3(1.0 + 1e-6, 1.0 + 1e-6, 0.0)));
        CHECK(scene.isInside(Vec3(1.0 - 1e-6, 1.0 - 1e-6, 1.0 - 1e-6)));
    }
}

TEST_CASE("closest points equal a double brute force", "[raycast][closestPoint]") {
    for (const Case& c : corpus()) {
        INFO(c.name);
        const RayScene scene(c.mesh);
        for (const Vec3& q : pointsFor(c.mesh, 1500, 31u)) {
            const likeness::testing::BruteClosest expected = likeness::testing::bruteClosest(c.mesh, q);
            const ClosestPoint got = scene.closestPoint(q);
            REQUIRE(got.face >= 0);
            REQUIRE(sameDistance(got.distance, expected.distance));
            // Several faces are closest where the point is nearest a shared edge or vertex.
            if (expected.secondDistance - expected.distance > 1e-9 * expected.distance)
                CHECK(got.face == expected.face);
            CHECK((got.point - q).norm() == Approx(got.distance).epsilon(1e-12));
            CHECK(likeness::testing::bruteDistanceToTriangle(c.mesh, got.point, got.face) <= 1e-9);
            const double u = got.barycentric.x(), v = got.barycentric.y();
            CHECK((u >= 0.0 && v >= 0.0 && u + v <= 1.0 + 1e-12));
            const auto& f = c.mesh.faces[got.face];
            const Vec3 p =
                (1 - u - v) * c.mesh.positions[f[0]] + u * c.mesh.positions[f[1]] + v * c.mesh.positions[f[2]];
            CHECK((p - got.point).norm() <= 1e-9);
            CHECK(got.normal.norm() == Approx(1.0));
        }
    }
}

TEST_CASE("isInside agrees with the winding number of a closed sphere", "[raycast][isInside]") {
    const mesh::TriangleMesh sphere = likeness::testing::icosphere(3, 80.0, Vec3(-12.0, 40.0, 7.0));
    const RayScene scene(sphere);
    int inside = 0, outside = 0;
    for (const Vec3& q : pointsFor(sphere, 3000, 41u)) {
        if (scene.closestPoint(q).distance < 1e-6) continue;  // on the surface either answer is right
        const bool expected = likeness::testing::windingNumber(sphere, q) > 0.5;
        REQUIRE(scene.isInside(q) == expected);
        ++(expected ? inside : outside);
    }
    CHECK(inside > 120);
    CHECK(outside > 1000);
    CHECK(scene.isInside(Vec3(-12.0, 40.0, 7.0)));
    CHECK_FALSE(scene.isInside(Vec3(-12.0, 40.0, 7.0 + 80.001)));
    CHECK(scene.isInside(Vec3(-12.0, 40.0, 7.0 + 0.99 * 80.0)));
}

TEST_CASE("batched queries equal single queries", "[raycast][batch]") {
    for (const Case& c : corpus()) {
        INFO(c.name);
        const RayScene scene(c.mesh);
        const std::vector<Ray> rays = raysFor(c.mesh, 5000, 51u);
        const std::vector<Hit> hits = scene.intersect(rays);
        REQUIRE(hits.size() == rays.size());
        for (std::size_t i = 0; i < rays.size(); ++i) {
            const Hit h = scene.intersect(rays[i]);
            REQUIRE(hits[i].hit == h.hit);
            REQUIRE(hits[i].face == h.face);
            REQUIRE(hits[i].distance == h.distance);
        }
        const std::vector<Vec3> points = pointsFor(c.mesh, 5000, 52u);
        const std::vector<ClosestPoint> closest = scene.closestPoints(points);
        REQUIRE(closest.size() == points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            const ClosestPoint p = scene.closestPoint(points[i]);
            REQUIRE(closest[i].face == p.face);
            REQUIRE(closest[i].distance == p.distance);
        }
        CHECK(scene.intersect(std::span<const Ray>()).empty());
    }
}

TEST_CASE("a RayScene refuses meshes it cannot trace", "[raycast][errors]") {
    using Catch::Matchers::Contains;
    CHECK_THROWS_AS(RayScene(mesh::TriangleMesh{}), Error);
    CHECK_THROWS_WITH(RayScene(mesh::TriangleMesh{}), Contains("no triangles"));
    mesh::TriangleMesh m = likeness::testing::cube(1.0);
    m.positions[3].y() = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(RayScene(m), Contains("vertex 3 has a non-finite coordinate"));
    m = likeness::testing::cube(1.0);
    m.faces[5][1] = 8;
    CHECK_THROWS_WITH(RayScene(m), Contains("face 5 refers to vertex 8"));
}

TEST_CASE("a RayScene can be moved and outlives its mesh", "[raycast]") {
    RayScene moved = [] {
        const mesh::TriangleMesh m = likeness::testing::cube(2.0);
        RayScene s(m);
        return s;
    }();
    const Hit h = moved.intersect(Ray{Vec3(0.0, 0.0, -10.0), Vec3::UnitZ()});
    REQUIRE(h.hit);
    CHECK(h.distance == Approx(8.0).epsilon(1e-12));
    CHECK(h.normal.z() == Approx(-1.0));
}

#include "raycast/triangle_queries.h"

#include <catch2/catch.hpp>

#include <random>

#include "raycast_fixtures.h"

using namespace likeness;
using namespace likeness::raycast;

TEST_CASE("closestPointOnTriangle finds the nearest point of random triangles", "[raycast][triangle]") {
    std::mt19937 rng(3u);
    std::uniform_real_distribution<double> s(-2.0, 2.0);
    for (int i = 0; i < 2000; ++i) {
        mesh::TriangleMesh m;
        for (int k = 0; k < 3; ++k) m.positions.emplace_back(s(rng), s(rng), s(rng));
        m.faces.emplace_back(0, 1, 2);
        const Vec3 q(s(rng), s(rng), s(rng));
        const Vec2 uv = closestPointOnTriangle(q, m.positions[0], m.positions[1], m.positions[2]);
        REQUIRE(uv.x() >= 0.0);
        REQUIRE(uv.y() >= 0.0);
        REQUIRE(uv.x() + uv.y() <= 1.0 + 1e-15);
        const Vec3 p = (1 - uv.x() - uv.y()) * m.positions[0] + uv.x() * m.positions[1] + uv.y() * m.positions[2];
        CHECK((p - q).norm() == Approx(likeness::testing::bruteDistanceToTriangle(m, q, 0)).epsilon(1e-10));
    }
}

TEST_CASE("intersectTriangle agrees with the plane-and-areas formula", "[raycast][triangle]") {
    std::mt19937 rng(5u);
    std::uniform_real_distribution<double> s(-2.0, 2.0);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        mesh::TriangleMesh m;
        for (int k = 0; k < 3; ++k) m.positions.emplace_back(s(rng), s(rng), s(rng));
        m.faces.emplace_back(0, 1, 2);
        raycast::Ray ray{Vec3(s(rng), s(rng), s(rng)), likeness::testing::randomDirection(rng)};
        ray.tNear = -std::numeric_limits<double>::infinity();  // the brute force then ignores t's sign too
        likeness::testing::BruteHit expected;
        const bool inside = likeness::testing::bruteRayTriangle(m, ray, 0, expected);
        const auto got =
            intersectTriangle(ray.origin, ray.direction, m.positions[0], m.positions[1], m.positions[2], true);
        if (inside && expected.edgeDistance < 1e-12) continue;
        REQUIRE(got.has_value() == inside);
        if (!inside) continue;
        ++hits;
        CHECK(got->t == Approx(expected.t).epsilon(1e-10).margin(1e-12));
        CHECK((got->barycentric - expected.barycentric).norm() <= 1e-10);
    }
    CHECK(hits > 100);
    CHECK_FALSE(intersectTriangle(Vec3::Zero(), Vec3::UnitX(), Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(0, 1, 1), false));
}

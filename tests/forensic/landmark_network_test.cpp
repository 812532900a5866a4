// The reference network: Delaunay's empty-circle property, and the unrolled network over a face.
#include <random>

#include <catch2/catch.hpp>

#include "forensic/landmark_network.h"

using namespace likeness;
using namespace likeness::forensic;

TEST_CASE("delaunay2d: counter-clockwise triangles with empty circumcircles, covering the hull", "[network]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    std::vector<Vec2> p;
    for (int i = 0; i < 60; ++i) p.emplace_back(u(rng), u(rng));
    const auto tris = delaunay2d(p);
    double area = 0;
    for (const auto& t : tris) {
        const Vec2 a = p[t[0]], b = p[t[1]], c = p[t[2]];
        const double twice = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        REQUIRE(twice > 0);
        area += 0.5 * twice;
        // Circumcentre and radius.
        const double d = 2 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
        const Vec2 centre((a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) +
                           c.squaredNorm() * (a.y() - b.y())) /
                              d,
                          (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) +
                           c.squaredNorm() * (b.x() - a.x())) /
                              d);
        const double r = (a - centre).norm();
        for (std::size_t k = 0; k < p.size(); ++k) {
            if (static_cast<int>(k) == t[0] || static_cast<int>(k) == t[1] || static_cast<int>(k) == t[2]) continue;
            REQUIRE((p[k] - centre).norm() > r - 1e-9);
        }
    }
    // Euler: a triangulation of n points with h on the hull has 2n - h - 2 triangles; check the area
    // instead against the hull by the shoelace formula of a gift-wrapped hull.
    std::vector<int> hull;
    int start = 0;
    for (int i = 1; i < static_cast<int>(p.size()); ++i)
        if (p[i].x() < p[start].x()) start = i;
    int at = start;
    do {
        hull.push_back(at);
        int next = (at + 1) % static_cast<int>(p.size());
        for (int i = 0; i < static_cast<int>(p.size()); ++i) {
            const Vec2 e = p[next] - p[at], f = p[i] - p[at];
            if (e.x() * f.y() - e.y() * f.x() < 0) next = i;
        }
        at = next;
    } while (at != start && hull.size() <= p.size());
    double hullArea = 0;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const Vec2 a = p[hull[i]], b = p[hull[(i + 1) % hull.size()]];
        hullArea += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
    CHECK(area == Approx(hullArea).epsilon(1e-9));
    CHECK(static_cast<int>(tris.size()) == 2 * static_cast<int>(p.size()) - static_cast<int>(hull.size()) - 2);
}

TEST_CASE("landmarkNetwork over points on a head-like cylinder: outward winding, long edges dropped", "[network]") {
    std::vector<Vec3> points;
    for (int a = -3; a <= 3; ++a)
        for (int h = 0; h < 4; ++h) {
            const double angle = a * 0.35;
            points.emplace_back(80 * std::sin(angle), 25.0 * h, 80 * std::cos(angle));
        }
    const auto tris = landmarkNetwork(points);
    REQUIRE(tris.size() == 2 * 6 * 3);
    for (const auto& t : tris) {
        const Vec3 n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
        const Vec3 centre = (points[t[0]] + points[t[1]] + points[t[2]]) / 3.0;
        CHECK(n.dot(Vec3(centre.x(), 0, centre.z())) > 0);  // outward
    }
    LandmarkNetworkOptions tight;
    tight.maxEdgeMm = 20.0;  // shorter than every edge
    CHECK(landmarkNetwork(points, tight).empty());
}

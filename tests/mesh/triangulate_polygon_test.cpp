#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "mesh/triangulate_polygon.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

// A polygon in the z = 0 plane, corners in order: positions and the indices 0..n-1.
struct Polygon {
    std::vector<Vec3> positions;
    std::vector<int> corners;
};

Polygon planar(const std::vector<Vec2>& xy) {
    Polygon p;
    for (const Vec2& q : xy) p.positions.emplace_back(q.x(), q.y(), 0.0);
    p.corners.resize(xy.size());
    std::iota(p.corners.begin(), p.corners.end(), 0);
    return p;
}

// The shoelace area of the polygon's (x, y) shadow: the true area of a planar polygon in z = 0.
double shoelace(const Polygon& p) {
    double a = 0.0;
    for (std::size_t k = 0; k < p.corners.size(); ++k) {
        const Vec3& u = p.positions[p.corners[k]];
        const Vec3& v = p.positions[p.corners[(k + 1) % p.corners.size()]];
        a += u.x() * v.y() - v.x() * u.y();
    }
    return a / 2.0;
}

// Sum of the triangles' areas signed along +z: equals the polygon's area only when no triangle is flipped
// and none overlaps another.
double signedAreaZ(const std::vector<Vec3>& positions, const std::vector<Eigen::Vector3i>& faces) {
    double a = 0.0;
    for (const auto& f : faces) a += (positions[f[1]] - positions[f[0]]).cross(positions[f[2]] - positions[f[0]]).z();
    return a / 2.0;
}

double area(const std::vector<Vec3>& positions, const std::vector<Eigen::Vector3i>& faces) {
    double a = 0.0;
    for (const auto& f : faces)
        a += (positions[f[1]] - positions[f[0]]).cross(positions[f[2]] - positions[f[0]]).norm();
    return a / 2.0;
}

// A regular polygon of `n` corners on the unit circle, counter-clockwise.
Polygon regular(int n) {
    std::vector<Vec2> xy;
    for (int k = 0; k < n; ++k)
        xy.emplace_back(std::cos(2 * std::numbers::pi * k / n), std::sin(2 * std::numbers::pi * k / n));
    return planar(xy);
}

// A comb of `teeth` unit-wide teeth of height `height` on a unit-high base, counter-clockwise: 4 * teeth corners.
Polygon comb(int teeth, double height) {
    std::vector<Vec2> xy = {{0, 0}, {2 * teeth - 1, 0}};
    for (int t = teeth - 1; t >= 0; --t) {
        xy.emplace_back(2 * t + 1, height);
        xy.emplace_back(2 * t, height);
        if (t > 0) {
            xy.emplace_back(2 * t, 1);
            xy.emplace_back(2 * t - 1, 1);
        }
    }
    return planar(xy);
}

// A star of `spikes` points between radii 1 and `inner`, counter-clockwise: 2 * spikes corners.
Polygon star(int spikes, double inner) {
    std::vector<Vec2> xy;
    for (int k = 0; k < 2 * spikes; ++k) {
        const double t = std::numbers::pi * k / spikes, r = k % 2 == 0 ? 1.0 : inner;
        xy.emplace_back(r * std::cos(t), r * std::sin(t));
    }
    return planar(xy);
}

// A spiral band of `turns` turns, 3 wide, traced out along its inner edge and back along its outer one,
// counter-clockwise: 2 * half corners. Only its two ends are ears at first, the classic slow case.
Polygon spiral(int half, double turns) {
    std::vector<Vec2> xy;
    for (int k = 0; k < half; ++k) {
        const double t = turns * 2 * std::numbers::pi * k / half;
        xy.emplace_back((1 + t) * std::cos(t), (1 + t) * std::sin(t));
    }
    for (int k = half - 1; k >= 0; --k) {
        const double t = turns * 2 * std::numbers::pi * k / half;
        xy.emplace_back((4 + t) * std::cos(t), (4 + t) * std::sin(t));
    }
    std::reverse(xy.begin(), xy.end());  // traced that way it runs clockwise
    return planar(xy);
}

void checkExactCover(const Polygon& p) {
    std::vector<Eigen::Vector3i> faces;
    const PolygonDrops drops = triangulatePolygon(p.positions, p.corners, faces);
    CHECK(drops.corners == 0);
    CHECK(drops.triangles == 0);
    CHECK(faces.size() == p.corners.size() - 2);
    const double truth = shoelace(p);
    CHECK(area(p.positions, faces) == Approx(truth).epsilon(1e-9));
    CHECK(signedAreaZ(p.positions, faces) == Approx(truth).epsilon(1e-9));
}

}  // namespace

TEST_CASE("triangulatePolygon: a convex polygon gives n-2 fan triangles", "[mesh][triangulate]") {
    const Polygon p = regular(12);
    checkExactCover(p);
    std::vector<Eigen::Vector3i> faces;
    triangulatePolygon(p.positions, p.corners, faces);
    CHECK(faces[0] == Eigen::Vector3i(0, 1, 2));  // the fan, as before, for convex polygons
    CHECK(faces[9] == Eigen::Vector3i(0, 10, 11));
}

TEST_CASE("triangulatePolygon: a large convex polygon is cut into short triangles, not a fan of slivers",
          "[mesh][triangulate]") {
    const Polygon p = regular(1000);
    checkExactCover(p);
    std::vector<Eigen::Vector3i> faces;
    triangulatePolygon(p.positions, p.corners, faces);
    // A surface sampler spends (longest edge / spacing)² samples on a triangle: about 2700 units for the
    // fan of a unit circle of 1000 corners, about (2 pi)² for rounds that halve the ring.
    double cost = 0.0;
    for (const auto& f : faces) {
        const Vec3 &a = p.positions[f[0]], &b = p.positions[f[1]], &c = p.positions[f[2]];
        cost += std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    }
    CHECK(cost < 100.0);
}

TEST_CASE("triangulatePolygon: concave L, comb and star keep their exact area", "[mesh][triangulate]") {
    checkExactCover(planar({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}));  // L: area 4
    CHECK(shoelace(planar({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}})) == 4.0);
    checkExactCover(comb(7, 5.0));
    checkExactCover(star(9, 0.3));
    checkExactCover(spiral(200, 3.0));
    // Clockwise corners: the triangles keep the polygon's winding.
    Polygon cw = comb(5, 3.0);
    std::reverse(cw.corners.begin(), cw.corners.end());
    std::vector<Eigen::Vector3i> faces;
    triangulatePolygon(cw.positions, cw.corners, faces);
    CHECK(signedAreaZ(cw.positions, faces) == Approx(-shoelace(comb(5, 3.0))));
}

TEST_CASE("triangulatePolygon: a tilted, slightly non-planar concave polygon uses its best-fit plane",
          "[mesh][triangulate]") {
    Polygon p = comb(4, 3.0);
    const double flat = shoelace(p);
    const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    for (std::size_t k = 0; k < p.positions.size(); ++k)
        p.positions[k] = r * (p.positions[k] + Vec3(0, 0, k % 2 ? 1e-4 : -1e-4)) + Vec3(1e6, -2e6, 3e6);  // far off
    std::vector<Eigen::Vector3i> faces;
    triangulatePolygon(p.positions, p.corners, faces);
    CHECK(faces.size() == p.corners.size() - 2);
    CHECK(area(p.positions, faces) == Approx(flat).epsilon(1e-4));  // the 0.1 um zig-zag adds a little
    // Every triangle faces the polygon's side, but for rounding 10⁶ mm from the origin: the comb's straight
    // stretches are no longer quite straight there, and a sliver along one may come out at -1e-10 mm².
    for (const auto& f : faces)
        CHECK((p.positions[f[1]] - p.positions[f[0]]).cross(p.positions[f[2]] - p.positions[f[0]]).dot(r.col(2)) >
              -1e-8);
}

TEST_CASE("triangulatePolygon: repeated corners and flat triangles are dropped and counted", "[mesh][triangulate]") {
    Polygon p = planar({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    std::vector<int> corners = {0, 1, 1, 1, 2, 3, 3, 0, 0};
    for (int k = 0; k < 230; ++k) corners.insert(corners.begin() + 2, 1);
    std::vector<Eigen::Vector3i> faces;
    PolygonDrops drops = triangulatePolygon(p.positions, corners, faces);
    CHECK(drops.corners == corners.size() - 4);
    CHECK(drops.triangles == 0);
    CHECK(faces.size() == 2);

    faces.clear();  // a triangle named twice is no polygon at all
    const std::vector<int> twice = {2, 2, 3, 3, 2};
    drops = triangulatePolygon(p.positions, twice, faces);
    CHECK(faces.empty());
    CHECK(drops.corners == 3);
    CHECK(drops.triangles == 1);

    faces.clear();  // collinear corners on an edge: the flat triangle goes, the area stays
    const Polygon q = planar({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
    drops = triangulatePolygon(q.positions, q.corners, faces);
    CHECK(drops.triangles + faces.size() == 5);
    CHECK(area(q.positions, faces) == Approx(3.0));
}

TEST_CASE("triangulatePolygon: degenerate and self-intersecting polygons give triangles, never throw",
          "[mesh][triangulate]") {
    std::vector<Eigen::Vector3i> faces;
    const Polygon line = planar({{0, 0}, {1, 0}, {2, 0}, {3, 0}});
    PolygonDrops drops = triangulatePolygon(line.positions, line.corners, faces);
    CHECK(faces.empty());
    CHECK(drops.triangles == 2);

    const Polygon bowtie = planar({{0, 0}, {2, 2}, {2, 0}, {0, 2}});  // lobes of opposite sign cancel
    faces.clear();
    drops = triangulatePolygon(bowtie.positions, bowtie.corners, faces);
    CHECK(faces.size() + drops.triangles == 2);
    CHECK(area(bowtie.positions, faces) > 0.0);

    const Polygon twice = star(5, 1.0);  // a pentagram traced as ten corners on one circle: all convex turns
    Polygon pentagram;
    pentagram.positions = twice.positions;
    for (int k = 0; k < 5; ++k) pentagram.corners.push_back((4 * k) % 10);
    faces.clear();
    triangulatePolygon(pentagram.positions, pentagram.corners, faces);
    CHECK(faces.size() == 3);
}

TEST_CASE("triangulatePolygon: a concave polygon at the corner limit is triangulated exactly", "[mesh][triangulate]") {
    for (const Polygon& p : {comb(16384, 3.0), star(32768, 0.5), spiral(32768, 20.0)}) {
        REQUIRE(p.corners.size() == 65536);
        std::vector<Eigen::Vector3i> faces;
        triangulatePolygon(p.positions, p.corners, faces);
        CHECK(faces.size() == p.corners.size() - 2);
        CHECK(area(p.positions, faces) == Approx(shoelace(p)).epsilon(1e-9));
    }
}

TEST_CASE("triangulatePolygon: random star-shaped polygons keep their area; random tangles stay in range",
          "[mesh][triangulate]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> radius(0.1, 1.0), unit(-1.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 4 + trial % 60;
        std::vector<Vec2> xy;  // simple: one corner per direction, at a random distance
        for (int k = 0; k < n; ++k) {
            const double t = 2 * std::numbers::pi * k / n, r = radius(rng);
            xy.emplace_back(r * std::cos(t), r * std::sin(t));
        }
        INFO("star-shaped, trial " << trial);
        checkExactCover(planar(xy));

        Polygon tangle;  // corners anywhere, some repeated: self-intersecting
        for (int k = 0; k < n; ++k) tangle.positions.emplace_back(unit(rng), unit(rng), 0.1 * unit(rng));
        for (int k = 0; k < n; ++k) tangle.corners.push_back(static_cast<int>(rng() % n));
        std::vector<Eigen::Vector3i> faces;
        const PolygonDrops drops = triangulatePolygon(tangle.positions, tangle.corners, faces);
        CHECK(faces.size() + drops.triangles <= std::max<std::size_t>(n - drops.corners, 3) - 2);
        for (const auto& f : faces)
            for (int c = 0; c < 3; ++c) CHECK((f[c] >= 0 && f[c] < n));
    }
}

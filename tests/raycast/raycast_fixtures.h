#pragma once
// Generated meshes and brute-force double references for the raycast tests (and the raycast benchmark).
// The references deliberately use other formulas than the library: plane intersection with area
// barycentrics for rays, and "plane projection or nearest edge" for closest points.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "raycast/ray.h"

namespace likeness::testing {

// ==== meshes ====

// An icosahedron subdivided `level` times (20 * 4^level faces), vertices on the sphere of `radius`
// around `center`, oriented outward.
inline mesh::TriangleMesh icosphere(int level, double radius, const Vec3& center = Vec3::Zero()) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    std::vector<Vec3i> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (Vec3& q : p) q.normalize();
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            p.push_back((p[a] + p[b]).normalized());
            const int id = static_cast<int>(p.size()) - 1;
            midpoint.emplace(key, id);
            return id;
        };
        std::vector<Vec3i> next;
        next.reserve(4 * f.size());
        for (const Vec3i& tri : f) {
            const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
            next.emplace_back(tri[0], a, c);
            next.emplace_back(tri[1], b, a);
            next.emplace_back(tri[2], c, b);
            next.emplace_back(a, b, c);
        }
        f = std::move(next);
    }
    mesh::TriangleMesh m;
    for (const Vec3& q : p) m.positions.push_back(center + radius * q);
    m.faces = std::move(f);
    return m;
}

// The axis-aligned cube of half-size `h` around the origin, each square split along a diagonal, oriented
// outward (12 faces, 8 vertices).
inline mesh::TriangleMesh cube(double h) {
    mesh::TriangleMesh m;
    for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
    // Corners of each square in counter-clockwise order seen from outside.
    const std::array<std::array<int, 4>, 6> squares = {
        {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
    for (const auto& s : squares) {
        m.faces.emplace_back(s[0], s[1], s[2]);
        m.faces.emplace_back(s[0], s[2], s[3]);
    }
    return m;
}

// `n` random, mutually crossing triangles in [-1,1]^3 with edges up to ~0.6, independent vertices.
inline mesh::TriangleMesh triangleSoup(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> c(-1.0, 1.0), e(-0.3, 0.3);
    mesh::TriangleMesh m;
    for (int i = 0; i < n; ++i) {
        const Vec3 center(c(rng), c(rng), c(rng));
        for (int k = 0; k < 3; ++k) m.positions.push_back(center + Vec3(e(rng), e(rng), e(rng)));
        m.faces.emplace_back(3 * i, 3 * i + 1, 3 * i + 2);
    }
    return m;
}

// ==== brute-force references ====

struct BruteHit {
    double t = std::numeric_limits<double>::infinity();
    int face = -1;
    Vec2 barycentric = Vec2::Zero();
    double edgeDistance = 0.0;  // min(u, v, 1-u-v): how far (barycentric) the hit is from the face's edges
};

// Hit of the line origin + t d with face f, by the plane and area barycentrics; nothing when outside.
inline bool bruteRayTriangle(const mesh::TriangleMesh& m, const raycast::Ray& ray, int f, BruteHit& out) {
    const Vec3& p0 = m.positions[m.faces[f][0]];
    const Vec3& p1 = m.positions[m.faces[f][1]];
    const Vec3& p2 = m.positions[m.faces[f][2]];
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const Vec3 n = e1.cross(e2);
    const double dn = n.dot(ray.direction);
    if (dn == 0.0 || n.squaredNorm() == 0.0) return false;
    const double t = n.dot(p0 - ray.origin) / dn;
    const Vec3 x = ray.origin + t * ray.direction;
    const double u = n.dot((x - p0).cross(e2)) / n.squaredNorm();
    const double v = n.dot(e1.cross(x - p0)) / n.squaredNorm();
    const double w = std::min({u, v, 1.0 - u - v});
    if (w < 0.0 || t < ray.tNear || t > ray.tFar) return false;
    out = BruteHit{t, f, Vec2(u, v), w};
    return true;
}

inline bool shareVertex(const mesh::TriangleMesh& m, int a, int b) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (m.faces[a][i] == m.faces[b][j]) return true;
    return false;
}

// Every hit in the ray's window sorted by t; hits within 1e-9 relative on faces sharing a vertex are
// one crossing, kept as the lowest face index (RayScene::intersectAll's rule).
inline std::vector<BruteHit> bruteAllHits(const mesh::TriangleMesh& m, const raycast::Ray& ray) {
    std::vector<BruteHit> hits;
    for (int f = 0; f < static_cast<int>(m.faceCount()); ++f) {
        BruteHit h;
        if (bruteRayTriangle(m, ray, f, h)) hits.push_back(h);
    }
    std::sort(hits.begin(), hits.end(),
              [](const BruteHit& a, const BruteHit& b) { return a.t < b.t || (a.t == b.t && a.face < b.face); });
    std::vector<BruteHit> merged;
    for (std::size_t begin = 0, end = 0; begin < hits.size(); begin = end) {
        const double tol = 1e-9 * std::max(1.0, std::abs(hits[begin].t));
        for (end = begin + 1; end < hits.size() && hits[end].t - hits[begin].t <= tol; ++end) {
        }
        std::vector<BruteHit> group(hits.begin() + static_cast<std::ptrdiff_t>(begin),
                                    hits.begin() + static_cast<std::ptrdiff_t>(end));
        std::sort(group.begin(), group.end(), [](const BruteHit& a, const BruteHit& b) { return a.face < b.face; });
        std::vector<BruteHit> kept;
        for (const BruteHit& h : group)
            if (std::none_of(kept.begin(), kept.end(),
                             [&](const BruteHit& k) { return shareVertex(m, k.face, h.face); }))
                kept.push_back(h);
        std::sort(kept.begin(), kept.end(), [](const BruteHit& a, const BruteHit& b) { return a.t < b.t; });
        merged.insert(merged.end(), kept.begin(), kept.end());
    }
    return merged;
}

inline double distanceToSegment(const Vec3& q, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double s = ab.squaredNorm() > 0.0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + s * ab - q).norm();
}

// Distance from q to face f: to the plane if the projection falls inside, else to the nearest edge.
inline double bruteDistanceToTriangle(const mesh::TriangleMesh& m, const Vec3& q, int f) {
    const Vec3& p0 = m.positions[m.faces[f][0]];
    const Vec3& p1 = m.positions[m.faces[f][1]];
    const Vec3& p2 = m.positions[m.faces[f][2]];
    const Vec3 n = (p1 - p0).cross(p2 - p0);
    if (n.squaredNorm() > 0.0) {
        const Vec3 x = q - n.dot(q - p0) / n.squaredNorm() * n;
        const double u = n.dot((x - p0).cross(p2 - p0)) / n.squaredNorm();
        const double v = n.dot((p1 - p0).cross(x - p0)) / n.squaredNorm();
        if (u >= 0.0 && v >= 0.0 && u + v <= 1.0) return (x - q).norm();
    }
    return std::min({distanceToSegment(q, p0, p1), distanceToSegment(q, p1, p2), distanceToSegment(q, p2, p0)});
}

// The nearest and second-nearest face distances from q.
struct BruteClosest {
    double distance = std::numeric_limits<double>::infinity();
    int face = -1;
    double secondDistance = std::numeric_limits<double>::infinity();
};

inline BruteClosest bruteClosest(const mesh::TriangleMesh& m, const Vec3& q) {
    BruteClosest c;
    for (int f = 0; f < static_cast<int>(m.faceCount()); ++f) {
        const double d = bruteDistanceToTriangle(m, q, f);
        if (d < c.distance) {
            c.secondDistance = c.distance;
            c.distance = d;
            c.face = f;
        } else if (d < c.secondDistance) {
            c.secondDistance = d;
        }
    }
    return c;
}

// Generalised winding number of a closed mesh around q (1 inside, 0 outside), by summing the solid
// angles of the faces (Van Oosterom & Strackee 1983).
inline double windingNumber(const mesh::TriangleMesh& m, const Vec3& q) {
    double sum = 0.0;
    for (const Vec3i& f : m.faces) {
        const Vec3 a = m.positions[f[0]] - q, b = m.positions[f[1]] - q, c = m.positions[f[2]] - q;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double num = a.dot(b.cross(c));
        const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        sum += 2.0 * std::atan2(num, den);
    }
    return sum / (4.0 * 3.14159265358979323846);
}

// ==== random queries ====

// A unit vector uniform on the sphere.
inline Vec3 randomDirection(std::mt19937& rng) {
    std::normal_distribution<double> g;
    Vec3 d;
    do d = Vec3(g(rng), g(rng), g(rng));
    while (d.squaredNorm() < 1e-12);
    return d.normalized();
}

// `n` rays for a mesh inside the box [lo, hi]: origins in the box grown by half its size, half aimed at
// random points of the box (mostly hits), half in random directions (many misses).
inline std::vector<raycast::Ray> randomRays(int n, const Vec3& lo, const Vec3& hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> s(0.0, 1.0);
    const Vec3 size = hi - lo;
    auto inBox = [&](double grow) {
        return Vec3(lo.x() - grow * size.x() + (1 + 2 * grow) * size.x() * s(rng),
                    lo.y() - grow * size.y() + (1 + 2 * grow) * size.y() * s(rng),
                    lo.z() - grow * size.z() + (1 + 2 * grow) * size.z() * s(rng));
    };
    std::vector<raycast::Ray> rays(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < rays.size(); ++i) {
        rays[i].origin = inBox(0.5);
        rays[i].direction = i % 2 == 0 ? Vec3((inBox(0.0) - rays[i].origin).normalized()) : randomDirection(rng);
    }
    return rays;
}

}  // namespace likeness::testing

#include "forensic/landmark_network.h"

#include <algorithm>
#include <cmath>

namespace likeness::forensic {
namespace {

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Whether d lies strictly inside the circumcircle of the counter-clockwise triangle (a, b, c).
bool inCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    const double ax = a.x() - d.x(), ay = a.y() - d.y();
    const double bx = b.x() - d.x(), by = b.y() - d.y();
    const double cx = c.x() - d.x(), cy = c.y() - d.y();
    const double det = (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay) +
                       (cx * cx + cy * cy) * (ax * by - bx * ay);
    return det > 0;
}

}  // namespace

std::vector<std::array<int, 3>> delaunay2d(std::span<const Vec2> input) {
    const int n = static_cast<int>(input.size());
    if (n < 3) return {};
    std::vector<Vec2> p(input.begin(), input.end());
    Vec2 lo = p[0], hi = p[0];
    for (const Vec2& q : p) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    const double span = std::max((hi - lo).maxCoeff(), 1e-9);
    const Vec2 mid = 0.5 * (lo + hi);
    // A super-triangle far outside every point.
    p.push_back(mid + Vec2(-20 * span, -10 * span));
    p.push_back(mid + Vec2(20 * span, -10 * span));
    p.push_back(mid + Vec2(0, 20 * span));
    std::vector<std::array<int, 3>> tris{{n, n + 1, n + 2}};
    for (int i = 0; i < n; ++i) {
        bool duplicate = false;
        for (int j = 0; j < i && !duplicate; ++j) duplicate = (p[i] - p[j]).norm() < 1e-9 * span;
        if (duplicate) continue;
        std::vector<std::array<int, 2>> boundary;
        std::vector<std::array<int, 3>> kept;
        for (const auto& t : tris) {
            if (inCircle(p[t[0]], p[t[1]], p[t[2]], p[i])) {
                for (int k = 0; k < 3; ++k) {
                    const std::array<int, 2> e{t[k], t[(k + 1) % 3]};
                    // An edge shared by two removed triangles appears once each way: cancel it.
                    auto twin = std::find(boundary.begin(), boundary.end(), std::array<int, 2>{e[1], e[0]});
                    if (twin != boundary.end())
                        boundary.erase(twin);
                    else
                        boundary.push_back(e);
                }
            } else {
                kept.push_back(t);
            }
        }
        for (const auto& e : boundary) kept.push_back({e[0], e[1], i});
        tris = std::move(kept);
    }
    std::vector<std::array<int, 3>> out;
    for (const auto& t : tris)
        if (t[0] < n && t[1] < n && t[2] < n && orient(p[t[0]], p[t[1]], p[t[2]]) > 0) out.push_back(t);
    return out;
}

std::vector<std::array<int, 3>> landmarkNetwork(std::span<const Vec3> points, const LandmarkNetworkOptions& options) {
    double radius = 0;
    for (const Vec3& q : points) radius += std::hypot(q.x(), q.z());
    radius = points.empty() ? 1.0 : radius / static_cast<double>(points.size());
    // Unroll: angle from the front (+Z), positive towards the subject's left (+X); height up.
    std::vector<Vec2> flat;
    for (const Vec3& q : points) flat.emplace_back(radius * std::atan2(q.x(), q.z()), q.y());
    std::vector<std::array<int, 3>> out;
    for (const auto& t : delaunay2d(flat)) {
        bool tooLong = false;
        for (int k = 0; k < 3; ++k) tooLong |= (points[t[k]] - points[t[(k + 1) % 3]]).norm() > options.maxEdgeMm;
        if (tooLong) continue;
        // Seen from outside, the unrolled (angle towards +X, up) axes are (right, up): counter-clockwise
        // in the plane is counter-clockwise from outside.
        out.push_back(t);
    }
    return out;
}

}  // namespace likeness::forensic

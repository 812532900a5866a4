// Seed 000, section IV (Skin Mesh Generation Module), A–C:
//   IV.A  intermediate points: each edge of the reference network cut into LOD equal segments, each
//         triangle subdivided regularly (eq. 1).
//   IV.B  projection: an interior point along its triangle's normal, an edge point along p = n1 + n2, the
//         sum of the normals of the triangles sharing the edge (eq. 2; a boundary edge has one); the point is
//         kept only when d < d_max. Both directions along the line are tried: the ray starts outside the
//         point and runs inwards, and its first hit is taken, so the outer bone surface wins.
//   IV.C  skin point p' = p_i + n_i l_i (eq. 3); inside a triangle l_i and n_i are blended from its three
//         landmarks by areas (eq. 4–8), on an edge from its two landmarks by distances (eq. 9–12). The
//         areas and distances are measured in the triangle's plane and along the edge: the projection is
//         perpendicular to both, so the weights are the point's place in the subdivision and sum to 1.
#include "methods/network_subdivision.h"

#include <algorithm>
#include <cmath>

#include "raycast/ray_scene.h"

namespace likeness::methods {
namespace {

// The triangle (p1, p2, p3)'s area vector: half the cross product.
Vec3 areaVector(const Vec3& p1, const Vec3& p2, const Vec3& p3) {
    return 0.5 * (p2 - p1).cross(p3 - p1);
}

}  // namespace

std::array<double, 3> areaWeights(const Vec3& p, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
    const Vec3 whole = areaVector(p1, p2, p3);
    const double area2 = whole.squaredNorm();
    // Signed areas in the plane: the component of each sub-triangle's area vector along the whole's.
    const double u = areaVector(p, p2, p3).dot(whole) / area2;  // eq. 6
    const double v = areaVector(p1, p, p3).dot(whole) / area2;  // eq. 7
    const double w = areaVector(p1, p2, p).dot(whole) / area2;  // eq. 8
    return {u, v, w};
}

std::array<double, 2> distanceWeights(const Vec3& p, const Vec3& p1, const Vec3& p2) {
    const Vec3 e = p2 - p1;
    const double t = (p - p1).dot(e) / e.squaredNorm();  // distance(p1, p') / distance(p1, p2) along the edge
    return {1.0 - t, t};                                 // eq. 11, 12
}

NetworkSubdivision::NetworkSubdivision(const std::vector<forensic::Dowel>& dowels,
                                       std::vector<std::array<int, 3>> triangles, int segments)
    : segments_(std::max(segments, 1)), triangles_(std::move(triangles)) {
    const int n = segments_;
    auto base = [&](int d) -> const Vec3& { return dowels[d].position; };
    // The network should face out of the skull, like the dowels; a mirrored scan turns it round.
    double facing = 0;
    for (const auto& t : triangles_)
        facing += areaVector(base(t[0]), base(t[1]), base(t[2]))
                      .dot(dowels[t[0]].direction + dowels[t[1]].direction + dowels[t[2]].direction);
    if (facing < 0) {
        flipped_ = true;
        for (auto& t : triangles_) std::swap(t[1], t[2]);
    }
    std::vector<Vec3> normals;
    for (const auto& t : triangles_) {
        const Vec3 a = areaVector(base(t[0]), base(t[1]), base(t[2]));
        normals.push_back(a.norm() > 0 ? Vec3(a.normalized()) : Vec3::Zero());
    }

    for (const auto& t : triangles_)
        for (int d : t) landmarkPoint_.try_emplace(d, 0);
    for (auto& [d, v] : landmarkPoint_) {
        v = static_cast<int>(points_.size());
        NetworkPoint p;
        p.reference = base(d);
        p.from = {d, d, d};
        p.weights = {1.0, 0.0, 0.0};
        points_.push_back(p);
    }
    landmarks_ = static_cast<int>(points_.size());
    std::map<std::pair<int, int>, Vec3> edgeAxis;  // eq. 2: sum of the normals of the triangles on the edge
    for (std::size_t k = 0; k < triangles_.size(); ++k)
        for (int e = 0; e < 3; ++e) {
            const int a = triangles_[k][e], b = triangles_[k][(e + 1) % 3];
            edgeAxis.try_emplace({std::min(a, b), std::max(a, b)}, Vec3::Zero()).first->second += normals[k];
        }
    for (const auto& [edge, axis] : edgeAxis) {
        edgeFirst_[edge] = static_cast<int>(points_.size());
        for (int i = 1; i < n; ++i) {
            const double s = double(i) / n;
            NetworkPoint p;
            p.reference = (1 - s) * base(edge.first) + s * base(edge.second);
            p.axis = axis.norm() > 0 ? Vec3(axis.normalized()) : Vec3::Zero();
            p.from = {edge.first, edge.second, edge.first};
            p.weights = {1 - s, s, 0.0};
            p.edge = true;
            points_.push_back(p);
        }
    }
    edgePoints_ = static_cast<int>(points_.size()) - landmarks_;
    for (std::size_t k = 0; k < triangles_.size(); ++k) {
        const auto& t = triangles_[k];
        interiorFirst_.push_back(static_cast<int>(points_.size()));
        for (int a = 1; a < n; ++a)
            for (int b = 1; a + b < n; ++b) {
                NetworkPoint p;
                p.reference = (double(n - a - b) * base(t[0]) + double(a) * base(t[1]) + double(b) * base(t[2])) / n;
                p.axis = normals[k];
                p.from = t;
                p.weights = {double(n - a - b) / n, double(a) / n, double(b) / n};
                points_.push_back(p);
            }
    }
}

int NetworkSubdivision::pointAt(std::size_t k, int a, int b) const {
    const int n = segments_;
    const auto& t = triangles_[k];
    auto edgePoint = [&](int from, int to, int step) {  // step-th of n along from -> to, 0 < step < n
        const int lo = std::min(from, to), hi = std::max(from, to);
        return edgeFirst_.at({lo, hi}) + (from == lo ? step : n - step) - 1;
    };
    if (a == 0 && b == 0) return landmarkPoint_.at(t[0]);
    if (a == n) return landmarkPoint_.at(t[1]);
    if (b == n) return landmarkPoint_.at(t[2]);
    if (b == 0) return edgePoint(t[0], t[1], a);
    if (a == 0) return edgePoint(t[0], t[2], b);
    if (a + b == n) return edgePoint(t[1], t[2], b);
    // Interior (a, b) with a, b >= 1, a + b <= n - 1, numbered row by row.
    int offset = 0;
    for (int r = 1; r < a; ++r) offset += n - 1 - r;
    return interiorFirst_[k] + offset + (b - 1);
}

std::vector<Eigen::Vector3i> NetworkSubdivision::faces() const {
    const int n = segments_;
    std::vector<Eigen::Vector3i> faces;
    for (std::size_t k = 0; k < triangles_.size(); ++k)
        for (int a = 0; a < n; ++a)
            for (int b = 0; a + b < n; ++b) {
                faces.emplace_back(pointAt(k, a, b), pointAt(k, a + 1, b), pointAt(k, a, b + 1));
                if (a + b + 2 <= n)
                    faces.emplace_back(pointAt(k, a + 1, b), pointAt(k, a + 1, b + 1), pointAt(k, a, b + 1));
            }
    return faces;
}

std::vector<NetworkHit> projectNetworkPoints(const forensic::SkullModel& skull, const std::vector<NetworkPoint>& points,
                                             std::size_t first, double maxMm, double maxOutwardMm) {
    const double dOut = std::max(maxMm, maxOutwardMm);
    std::vector<raycast::Ray> rays;
    std::vector<std::size_t> cast;  // the point of each ray
    for (std::size_t i = first; i < points.size(); ++i) {
        if (points[i].axis.squaredNorm() == 0 || !(maxMm > 0)) continue;
        raycast::Ray ray;
        ray.origin = points[i].reference + dOut * points[i].axis;
        ray.direction = -points[i].axis;
        ray.tFar = dOut + maxMm;
        rays.push_back(ray);
        cast.push_back(i);
    }
    std::vector<raycast::Hit> hits(points.size());
    const std::vector<raycast::Hit> found = skull.scene().intersect(rays);
    for (std::size_t r = 0; r < cast.size(); ++r) hits[cast[r]] = found[r];
    std::vector<NetworkHit> out(points.size());
    for (std::size_t i = first; i < points.size(); ++i) {
        const NetworkPoint& p = points[i];
        const raycast::Hit& h = hits[i];
        const double d = h.hit ? (h.point - p.reference).norm() : maxMm;
        const bool outside = h.hit && (h.point - p.reference).dot(p.axis) > 0;
        if (!h.hit || !(d < (outside ? dOut : maxMm))) continue;
        out[i].accepted = true;
        out[i].point = h.point;
        out[i].along = (h.point - p.reference).dot(p.axis);
    }
    return out;
}

std::array<double, 3> blendWeights(const NetworkPoint& p, const Vec3& at, const std::vector<forensic::Dowel>& dowels) {
    const Vec3 &p1 = dowels[p.from[0]].position, &p2 = dowels[p.from[1]].position, &p3 = dowels[p.from[2]].position;
    if (p.edge) {
        if ((p2 - p1).squaredNorm() > 1e-12) {
            const auto w = distanceWeights(at, p1, p2);
            return {w[0], w[1], 0.0};
        }
    } else if (areaVector(p1, p2, p3).squaredNorm() >
               1e-12 * std::pow((p2 - p1).squaredNorm() + (p3 - p1).squaredNorm(), 2)) {
        return areaWeights(at, p1, p2, p3);
    }
    return p.weights;
}

Vec3 blendedDirection(const NetworkPoint& p, const std::array<double, 3>& weights,
                      const std::vector<forensic::Dowel>& dowels) {
    Vec3 direction = Vec3::Zero();
    for (int k = 0; k < 3; ++k) direction += weights[k] * dowels[p.from[k]].direction;
    return direction.norm() > 0 ? Vec3(direction.normalized()) : p.axis;
}

}  // namespace likeness::methods

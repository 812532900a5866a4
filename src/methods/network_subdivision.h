#pragma once
// Seed 000, "Computerized Three-Dimensional Craniofacial Reconstruction from Skulls Based on Landmarks",
// section IV.A–C, once for both of its users: the template-free method (TemplateFreeReconstructor, which
// meshes every point) and the H-spline fit's extra dowels (generateExtraDowels, which keeps the points that
// meet bone). The reference network's triangles over the dowels are subdivided regularly (IV.A), every new
// point is projected onto the skull along its axis and kept within d_max (IV.B), and its depth and
// direction are blended from its landmarks by areas or distances (IV.C).

#include <array>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

#include "core/types.h"
#include "forensic/dowel.h"
#include "forensic/skull_model.h"

namespace likeness::methods {

// A point of the subdivision.
struct NetworkPoint {
    Vec3 reference = Vec3::Zero();  // on the network, before projection (skull coordinates, mm)
    // Unit projection direction: an interior point's triangle normal, an edge point's n1 + n2 (eq. 2); zero
    // for a landmark and for the points of a degenerate triangle.
    Vec3 axis = Vec3::Zero();
    std::array<int, 3> from{};        // the dowels it blends (an edge point's third repeats its first)
    std::array<double, 3> weights{};  // its place in the subdivision (kept where the triangle is degenerate)
    bool edge = false;                // on a network edge: blended by distances (eq. 9–12), not areas (eq. 4–8)
};

// IV.A: the network subdivided. Each edge is cut into `segments` (the paper's LOD) equal parts, so a triangle
// gets sum_{i=1}^{LOD-2} i interior points (eq. 1). The paper also calls LOD "the number of evaluation
// points on one edge minus two", one more than eq. 1 gives; we follow the equation.
class NetworkSubdivision {
  public:
    // `triangles`: dowel indices over `dowels` (bases on the skull, unit directions out of it). When the
    // network faces into the skull on the whole (a mirrored scan) every triangle is turned round.
    // `segments` >= 1.
    NetworkSubdivision(const std::vector<forensic::Dowel>& dowels, std::vector<std::array<int, 3>> triangles,
                       int segments);

    // The triangles as used, and whether they were turned round.
    const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
    bool flipped() const { return flipped_; }
    // Every triangle corner once (by dowel index), then segments - 1 points per edge (edge by edge, from the
    // lower dowel index to the higher), then each triangle's interior points (triangle by triangle).
    const std::vector<NetworkPoint>& points() const { return points_; }
    int landmarkCount() const { return landmarks_; }
    int edgePointCount() const { return edgePoints_; }
    int interiorPointCount() const { return static_cast<int>(points_.size()) - landmarks_ - edgePoints_; }
    // The point at barycentric ((n - a - b), a, b) / n of triangle k (n = segments).
    int pointAt(std::size_t k, int a, int b) const;
    // IV.D: the faces of each triangle's regular subdivision, wound like the triangle; points on a shared
    // edge are shared, so the faces make one consistently oriented surface over the network.
    std::vector<Eigen::Vector3i> faces() const;

  private:
    int segments_;
    std::vector<std::array<int, 3>> triangles_;
    bool flipped_ = false;
    std::vector<NetworkPoint> points_;
    int landmarks_ = 0, edgePoints_ = 0;
    std::map<int, int> landmarkPoint_;              // dowel -> point
    std::map<std::pair<int, int>, int> edgeFirst_;  // edge -> its first intermediate point
    std::vector<int> interiorFirst_;                // triangle -> its first interior point
};

// IV.B: where a point meets the skull along its axis.
struct NetworkHit {
    bool accepted = false;      // bone within d_max (maxOutwardMm where the bone lies outside the network)
    Vec3 point = Vec3::Zero();  // the bone point, when accepted
    double along = 0.0;         // its signed distance along the axis (positive outside the network), mm
};

// Projects `points` from index `first` on (the landmarks before it are on the skull already): a ray starts
// maxOutwardMm outside the point and runs maxOutwardMm + maxMm inwards along the axis, and its first hit is
// taken, so the outer bone surface wins over the inner table or the far wall of a sinus when both lie within
// reach. maxOutwardMm >= maxMm (the paper: equal). A point without an axis, or maxMm <= 0, is not accepted.
std::vector<NetworkHit> projectNetworkPoints(const forensic::SkullModel& skull, const std::vector<NetworkPoint>& points,
                                             std::size_t first, double maxMm, double maxOutwardMm);

// IV.C: the blend weights of `p` at the skull point `at`: by distances along its edge (eq. 9–12) or by areas
// in its triangle's plane (eq. 4–8), measured from the dowels' bases; the subdivision's own weights where
// the edge or triangle is degenerate (two landmarks on one spot). Sum to 1.
std::array<double, 3> blendWeights(const NetworkPoint& p, const Vec3& at, const std::vector<forensic::Dowel>& dowels);

// Eq. 5 / 10: the dowels' directions blended by `weights`, unit; `p.axis` where the blend vanishes.
Vec3 blendedDirection(const NetworkPoint& p, const std::array<double, 3>& weights,
                      const std::vector<forensic::Dowel>& dowels);

// Eq. 6–8: the area weights (u, v, w) of point p in triangle (p1, p2, p3), areas signed in the triangle's
// plane (p's offset along the normal does not count). Sum to 1.
std::array<double, 3> areaWeights(const Vec3& p, const Vec3& p1, const Vec3& p2, const Vec3& p3);

// Eq. 11–12: the distance weights (u, v) of point p on edge (p1, p2), distances along the edge. Sum to 1.
std::array<double, 2> distanceWeights(const Vec3& p, const Vec3& p1, const Vec3& p2);

}  // namespace likeness::methods

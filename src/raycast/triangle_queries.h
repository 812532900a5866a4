#pragma once
// Exact double-precision queries against one triangle (p0, p1, p2), used to refine Embree's float answers.

#include <optional>

#include "core/types.h"

namespace likeness::raycast {

// Ray parameter and barycentrics of the intersection of the line origin + t * direction with the
// triangle's plane (Möller–Trumbore): point = (1-u-v) p0 + u p1 + v p2.
struct TriangleRayHit {
    double t = 0.0;
    Vec2 barycentric = Vec2::Zero();
};

// Möller–Trumbore intersection, two-sided. Returns nothing when the line is parallel to the plane or the
// triangle is degenerate; with `requireInside` also when (u,v) lies outside the triangle. Does not look
// at t's sign or at any ray window.
std::optional<TriangleRayHit> intersectTriangle(const Vec3& origin, const Vec3& direction, const Vec3& p0,
                                                const Vec3& p1, const Vec3& p2, bool requireInside);

// The point of triangle (p0, p1, p2) closest to `q` as barycentrics (u,v) in the convention above
// (Ericson, Real-Time Collision Detection, 5.1.5). For a zero-area triangle the result is a point of the
// triangle but not necessarily the closest one.
Vec2 closestPointOnTriangle(const Vec3& q, const Vec3& p0, const Vec3& p1, const Vec3& p2);

// Unit normal (p1-p0) x (p2-p0), or zero for a degenerate triangle.
Vec3 triangleNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2);

}  // namespace likeness::raycast

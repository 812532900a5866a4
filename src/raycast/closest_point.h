#pragma once
// The point of a RayScene's surface nearest to a query point.

#include <limits>

#include "core/types.h"

namespace likeness::raycast {

struct ClosestPoint {
    Vec3 point = Vec3::Zero();                                  // on the surface, mm
    double distance = std::numeric_limits<double>::infinity();  // Euclidean distance to the query, mm
    int face = -1;                                              // index into TriangleMesh::faces
    Vec2 barycentric = Vec2::Zero();  // (u,v) in [0,1], u+v <= 1: point = (1-u-v) p0 + u p1 + v p2
    Vec3 normal = Vec3::Zero();       // unit geometric normal of the face, winding-oriented
};

}  // namespace likeness::raycast

#pragma once
// Where a ray meets a triangle of a RayScene.

#include <limits>

#include "core/types.h"

namespace likeness::raycast {

// A ray-triangle intersection; when `hit` is false the other fields keep their defaults.
struct Hit {
    bool hit = false;
    double distance = std::numeric_limits<double>::infinity();  // ray parameter t (mm for a unit direction)
    int face = -1;                                              // index into TriangleMesh::faces
    Vec2 barycentric = Vec2::Zero();  // (u,v): point = (1-u-v) p0 + u p1 + v p2 (Embree's convention)
    Vec3 point = Vec3::Zero();        // origin + distance * direction, mm
    Vec3 normal = Vec3::Zero();       // unit geometric normal (p1-p0) x (p2-p0) of the face, winding-oriented
};

}  // namespace likeness::raycast

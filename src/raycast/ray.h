#pragma once
// A ray for the ray-casting queries: the points origin + t * direction with tNear <= t <= tFar.

#include <limits>

#include "core/types.h"

namespace likeness::raycast {

// `direction` must be non-zero but need not be unit length; t (and so tNear, tFar and Hit::distance)
// is measured in multiples of |direction|, i.e. in mm when the direction is a unit vector.
struct Ray {
    Vec3 origin = Vec3::Zero();  // mm
    Vec3 direction = Vec3::UnitZ();
    double tNear = 0.0;  // >= 0
    double tFar = std::numeric_limits<double>::infinity();
};

}  // namespace likeness::raycast

#pragma once
// One thing the fitted surface must do: pass through `target` at parameter (u,v) and, when a
// target normal is given, have its tangent plane perpendicular to it there.

#include <optional>

#include "core/types.h"

namespace likeness::fitting {

struct Constraint {
    Vec2 uv = Vec2::Zero();        // surface parameter the target pulls
    Vec3 target = Vec3::Zero();    // mm
    std::optional<Vec3> normal;    // unit target normal (its tangent plane), oriented outward
    double weight = 1.0;           // relative weight where constraints compete (> 0)
    int dataSet = 0;               // data set id, bound to levels by the FitPlan
};

}  // namespace likeness::fitting

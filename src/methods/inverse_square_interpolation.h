#pragma once
// The dowel interpolation of seed 001 (section 15.3): a point's displacement direction and length from
// the contributing dowels, each weighted by the inverse square of its distance to the point.

#include <span>

#include "core/types.h"

namespace likeness::methods {

// One contributing dowel: its base (mm), its direction (any frame the caller chooses; need not be unit)
// and its length (the tissue depth, mm).
struct WeightedDowel {
    Vec3 base = Vec3::Zero();
    Vec3 direction = Vec3::UnitZ();
    double length = 0.0;
};

struct InterpolatedDisplacement {
    Vec3 direction = Vec3::Zero();  // unit, in the dowels' frame; zero when the weighted sum cancels
    double length = 0.0;            // mm
};

// direction = unit(Σ dir_i / dist_i²), length = Σ (len_i / dist_i²) / Σ (1 / dist_i²), dist_i = |x - base_i|.
// At a dowel's base (dist < 1e-9 mm) that dowel's own unit direction and length. Precondition: non-empty.
InterpolatedDisplacement inverseSquareDisplacement(const Vec3& x, std::span<const WeightedDowel> dowels);

}  // namespace likeness::methods

// Seed 001 (Linköping thesis), section 15.3, "Perform Mesh Calculations":
//   direction = || Σ_{i=1..N} dir_i / dist_i² ||                      (normalised sum)
//   distance  = Σ_{i=1..N} len_i / dist_i²  /  Σ_{i=1..N} 1 / dist_i²
// with dir_i, len_i the direction and length of the i-th contributing dowel and dist_i its distance to
// the vertex's projected position on the skull.
#include "methods/inverse_square_interpolation.h"

#include <cassert>

namespace likeness::methods {

InterpolatedDisplacement inverseSquareDisplacement(const Vec3& x, std::span<const WeightedDowel> dowels) {
    assert(!dowels.empty());
    Vec3 direction = Vec3::Zero();
    double weighted = 0.0, total = 0.0;
    for (const WeightedDowel& d : dowels) {
        const double r2 = (x - d.base).squaredNorm();
        if (r2 < 1e-18) return {d.direction.normalized(), d.length};
        direction += d.direction / r2;
        weighted += d.length / r2;
        total += 1.0 / r2;
    }
    const double norm = direction.norm();
    return {norm > 0.0 ? Vec3(direction / norm) : Vec3::Zero(), weighted / total};
}

}  // namespace likeness::methods

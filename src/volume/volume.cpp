#include "volume/volume.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace likeness::volume {

Volume::Volume(const Vec3i& dims, const Vec3& spacing, const Vec3& origin, const Mat3& direction)
    : dims_(dims), spacing_(spacing), origin_(origin), direction_(direction), inverseDirection_(direction.inverse()) {
    assert(dims.minCoeff() > 0);
    assert(spacing.minCoeff() > 0.0);
    voxels_.assign(static_cast<std::size_t>(dims.x()) * dims.y() * dims.z(), 0.0f);
}

float Volume::sampleIndex(const Vec3& ijk, float outside) const {
    if (empty()) return outside;
    int base[3];
    double frac[3];
    for (int a = 0; a < 3; ++a) {
        const double x = ijk[a];
        const int n = dims_[a];
        if (!(x >= 0.0 && x <= n - 1)) return outside;  // also rejects NaN
        base[a] = std::min(static_cast<int>(std::floor(x)), std::max(n - 2, 0));
        frac[a] = x - base[a];
    }
    // Axes of size 1 have no neighbour: clamp the upper corner onto the lower one.
    const int di = dims_.x() > 1 ? 1 : 0;
    const int dj = dims_.y() > 1 ? 1 : 0;
    const int dk = dims_.z() > 1 ? 1 : 0;
    const int i = base[0], j = base[1], k = base[2];
    const double fx = frac[0], fy = frac[1], fz = frac[2];
    const double c00 = at(i, j, k) * (1 - fx) + at(i + di, j, k) * fx;
    const double c10 = at(i, j + dj, k) * (1 - fx) + at(i + di, j + dj, k) * fx;
    const double c01 = at(i, j, k + dk) * (1 - fx) + at(i + di, j, k + dk) * fx;
    const double c11 = at(i, j + dj, k + dk) * (1 - fx) + at(i + di, j + dj, k + dk) * fx;
    const double c0 = c00 * (1 - fy) + c10 * fy;
    const double c1 = c01 * (1 - fy) + c11 * fy;
    return static_cast<float>(c0 * (1 - fz) + c1 * fz);
}

}  // namespace likeness::volume

#pragma once
// Surfaces shared by the spline and fitting tests.

#include <random>

#include "spline/generic_head.h"
#include "spline/hierarchical_surface.h"

namespace likeness::testing {

// An open bicubic patch over [0,1]^2 (cells x cells), a gently curved sheet z = f(x, y), x,y in mm.
inline spline::TensorSurface openPatch(int cells = 4, double size = 100.0) {
    spline::SurfaceDomain d;
    d.cellsU = cells;
    d.cellsV = cells;
    d.periodicU = false;
    d.closedCrown = false;
    spline::TensorSurface t(d);
    for (int j = -1; j <= cells + 1; ++j)
        for (int i = -1; i <= cells + 1; ++i) {
            const double x = size * i / cells, y = size * j / cells;
            t.controlPoint(i, j) = Vec3(x, y, 0.002 * (x - 50) * (y - 30));
        }
    return t;
}

// Random perturbation of every stored control point by up to `amp` mm.
inline void jitter(spline::TensorSurface& t, double amp, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-amp, amp);
    for (Vec3& p : t.controlPoints()) p += Vec3(U(rng), U(rng), U(rng));
}

// The generic head with levels 1 and 2 refined everywhere and random offsets on both.
inline spline::HierarchicalSurface detailedHead(unsigned seed = 3) {
    spline::HierarchicalSurface h = spline::makeGenericHead();
    h.refineAll(0);
    h.refineAll(1);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-1.5, 1.5);
    for (int l = 1; l <= 2; ++l) {
        auto pts = h.activeControlPoints(l);
        std::vector<Vec3> offs;
        for (std::size_t k = 0; k < pts.size(); ++k) offs.emplace_back(U(rng), U(rng), U(rng));
        h.setOffsets(l, pts, offs);
    }
    return h;
}

}  // namespace likeness::testing

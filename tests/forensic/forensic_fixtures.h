#pragma once
// Surfaces and files shared by the forensic tests.

#include <cmath>
#include <cstdlib>
#include <string>

#include "spline/generic_head.h"
#include "spline/hierarchical_surface.h"

namespace likeness::testing {

// A known head-like H-spline in the template frame: the generic head (level 0) with a nose, brow and
// chin added as smooth level-1 offsets along the normal.
inline spline::HierarchicalSurface analyticHead() {
    spline::HierarchicalSurface h = spline::makeGenericHead();
    h.refineAll(0);
    const auto points = h.activeControlPoints(1);
    std::vector<Vec3> offsets;
    const spline::SurfaceDomain& d = h.domain(1);
    for (const auto& [i, j] : points) {
        const double u = double(i) / d.cellsU, v = double(j) / d.cellsV;
        auto bump = [&](double cu, double cv, double su, double sv, double amp) {
            const double du = (u - cu) / su, dv = (v - cv) / sv;
            return amp * std::exp(-0.5 * (du * du + dv * dv));
        };
        const double n =
            bump(0.5, 0.6, 0.03, 0.06, 14.0) + bump(0.5, 0.72, 0.08, 0.03, 4.0) + bump(0.5, 0.42, 0.05, 0.04, 5.0);
        offsets.emplace_back(0.0, 0.0, n);
    }
    h.setOffsets(1, points, offsets);
    return h;
}

// The CGAL sample head (Debian libcgal-demo, data/meshes/head.off) when LIKENESS_CGAL_HEAD names it.
inline std::string cgalHead() {
    const char* p = std::getenv("LIKENESS_CGAL_HEAD");
    return p ? std::string(p) : std::string();
}

}  // namespace likeness::testing

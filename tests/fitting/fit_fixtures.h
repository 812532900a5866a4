#pragma once
// Constraint sets for the fitting tests.

#include <cmath>

#include "fitting/constraint.h"
#include "spline/hierarchical_surface.h"

namespace likeness::testing {

// A constraint `height` mm above the surface along its normal at (u,v), optionally with the
// normal tilted by `tiltDeg` toward dv.
inline fitting::Constraint raised(const spline::HierarchicalSurface& s, double u, double v, double height,
                                  double tiltDeg = -1.0, int dataSet = 0) {
    const spline::SurfacePoint sp = s.evaluate(u, v);
    fitting::Constraint c;
    c.uv = Vec2(u, v);
    c.target = sp.position + height * sp.normal;
    if (tiltDeg >= 0.0) {
        const double a = tiltDeg * 3.14159265358979323846 / 180.0;
        const Vec3 t = (sp.dv - sp.dv.dot(sp.normal) * sp.normal).normalized();
        c.normal = (std::cos(a) * sp.normal + std::sin(a) * t).normalized();
    }
    c.dataSet = dataSet;
    return c;
}

}  // namespace likeness::testing

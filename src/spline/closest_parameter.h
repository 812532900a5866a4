#pragma once
// The parameter (u,v) of a surface nearest to a point in space: the foot point of the point on the
// surface. Starts from the nearest sample of a coarse parameter grid and polishes by Newton's method on
// f(u,v) = |S(u,v) - p|^2 / 2 (exact gradient and Hessian, from the first and second partials of the
// bicubic), with Levenberg-Marquardt damping where the Hessian is not positive definite (near the crown
// pole) or a step does not decrease f.

#include <vector>

#include "core/types.h"
#include "spline/hierarchical_surface.h"
#include "spline/tensor_surface.h"

namespace likeness::spline {

struct ClosestParameterOptions {
    int gridU = 64;            // coarse start grid: samples around (periodic u) or across
    int gridV = 48;            // intervals from v = 0 to v = 1
    int starts = 3;            // Newton runs from this many best grid samples (guards against local minima)
    int maxIterations = 40;    // Newton iterations per run
    double tolerance = 1e-12;  // stop when a step moves (u,v) less than this
};

struct ClosestParameterResult {
    Vec2 uv = Vec2::Zero();     // u in [0,1) when periodic, v in [0,1]
    Vec3 point = Vec3::Zero();  // S(u,v), mm
    double distance = 0.0;      // |S(u,v) - p|, mm
    int iterations = 0;         // Newton iterations of the winning run
    bool converged = false;     // the winning run's last step was below the tolerance
};

// Stateful form for many queries on one surface: keeps the surface and its start grid.
// The grid costs (gridU * (gridV+1)) evaluations once; each query is a linear scan of the grid plus
// a few Newton runs of ~5 evaluations each.
class ClosestParameterFinder {
  public:
    explicit ClosestParameterFinder(const TensorSurface& surface, const ClosestParameterOptions& options = {});
    explicit ClosestParameterFinder(const HierarchicalSurface& surface, const ClosestParameterOptions& options = {})
        : ClosestParameterFinder(surface.flattened(), options) {}

    // The global search: grid start, then Newton.
    ClosestParameterResult find(const Vec3& point) const;
    // Newton from a given start only (warm start when the point moved little); the result is a
    // local minimum of the distance.
    ClosestParameterResult polish(const Vec3& point, const Vec2& start) const;

    const TensorSurface& surface() const { return surface_; }

  private:
    TensorSurface surface_;
    ClosestParameterOptions options_;
    std::vector<Vec2> gridUV_;
    std::vector<Vec3> gridPoints_;
};

// One-shot global search on `surface` (builds a finder; use the class for many points).
ClosestParameterResult closestParameter(const HierarchicalSurface& surface, const Vec3& point,
                                        const ClosestParameterOptions& options = {});

}  // namespace likeness::spline

#pragma once
// What a fit reports. Not converging is a result (converged = false), never an exception.

#include <string>
#include <vector>

namespace likeness::fitting {

struct ConstraintResidual {
    double distance = 0.0;       // |S(u,v) - target|, mm
    double normalAngleDeg = -1;  // angle between surface and target normals; -1 when no target normal
};

struct StepStatistics {
    int level = 0;
    double displacementFraction = 1.0;
    int constraints = 0;         // constraints bound to this step
    int iterations = 0;          // passes (scattered) or solves (least-norm)
    double maxBefore = 0.0;      // largest position residual of the bound constraints before the step, mm
    double maxAfter = 0.0;
    double meanAfter = 0.0;
    double maxAngleAfterDeg = 0.0;
    double timeMs = 0.0;
};

struct FitResult {
    std::vector<ConstraintResidual> residuals;  // one per constraint, in input order
    std::vector<StepStatistics> steps;
    int iterations = 0;
    bool converged = false;
    double maxResidual = 0.0;   // over all constraints, mm
    double meanResidual = 0.0;
    double maxNormalAngleDeg = 0.0;
    double timeMs = 0.0;
};

// A fixed-width table: one row per step, then the totals.
std::string formatFitReport(const FitResult& result);

}  // namespace likeness::fitting

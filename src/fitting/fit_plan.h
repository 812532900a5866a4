#pragma once
// How a fit proceeds: a list of (level, displacement fraction) steps, which data sets each level
// may fit, and the tolerances. Seed 002: "a displacement fraction (DF) that controls the
// percentage of the fit to be performed at each resolution level".

#include <map>
#include <set>
#include <string>
#include <vector>

namespace likeness::fitting {

struct FitStep {
    int level = 0;
    double displacementFraction = 1.0;  // share of the remaining residual removed at this step, (0, 1]
    bool operator==(const FitStep&) const = default;
};

enum class FitRoute {
    Scattered,  // seed 002 equations 6–8 (positions) and 10–11 (tangents), iterated at the last step
    LeastNorm,  // exact least-norm displacement meeting every constraint at a level (sparse solve)
};

struct FitPlan {
    std::vector<FitStep> steps;
    // Data set -> the levels it is fitted at. A data set not listed is fitted at every level.
    std::map<int, std::vector<int>> dataSetLevels;
    // Data sets that shape the surface in their own steps only: the last step neither iterates them to
    // tolerance nor waits for them (guide points that need not be met exactly, e.g. extra dowels).
    std::set<int> softDataSets;

    bool bindsToLevel(int dataSet, int level) const;
    // Throws Error when a step's level is missing from a surface of `levelCount` levels or a DF is
    // outside (0, 1].
    void validate(int levelCount) const;
    // "L0:1.00 L1:0.70 L2:1.00"
    std::string describe() const;

    // Steps (0, df), (1, df), ... (levels-1, 1.0).
    static FitPlan uniform(int levels, double displacementFraction = 1.0);
};

struct FitOptions {
    FitRoute route = FitRoute::Scattered;
    double tolerance = 0.01;          // mm: largest position residual at the end
    double normalToleranceDeg = 0.5;  // largest angle between surface and target normals at the end
    int maxIterations = 200;          // cap on iterations of the last step
    double stallTolerance =
        1e-4;                 // stop iterating when an iteration improves the largest residual less than this share
    bool fitTangents = true;  // use target normals where given (Appendix A)
    // Scattered route: the last step's passes are combined by Anderson acceleration over this many
    // passes (anderson_acceleration.h); 0 iterates plain passes.
    int accelerationDepth = 5;
    double damping = 1e-10;   // least-norm route: Tikhonov term relative to the mean diagonal
    // A constraint is fitted at a level >= 1 only where that level's unknowns carry at least this
    // share of its basis weight; elsewhere (outside a refined region, at its rim, beside the locked
    // crown rows) few unknowns act, and fitting there would need large, oscillating displacements.
    double minimumCoverage = 0.5;
};

}  // namespace likeness::fitting

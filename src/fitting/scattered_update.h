#pragma once
// One pass of multi-point direct manipulation (seed 002, equations 6–8, and Appendix A,
// equations 10–11): every data row asks for a change of the surface (or of a partial) at its
// parameter; each unknown moves by the weighted average of the per-row least-norm displacements.

#include <vector>

#include "core/types.h"
#include "spline/hierarchical_surface.h"

namespace likeness::fitting {

enum class BasisKind { Position, DerivativeU, DerivativeV };

// Reusable accumulation buffers for one level (sized to its unknowns).
class ScatteredUpdate {
public:
    // rows[k] with requested change deltas[k] and weight weights[k]; `kind` picks the basis
    // (B_u B_v, dB_u/du B_v or B_u dB_v/dv). Outputs the unknowns touched and their displacements.
    void compute(const std::vector<const spline::DofStencil*>& rows, BasisKind kind, const std::vector<Vec3>& deltas,
                 const std::vector<double>& weights, int dofCount, std::vector<int>& dofs, std::vector<Vec3>& displacements);

private:
    std::vector<Vec3> numerator_;
    std::vector<double> denominator_;
};

}  // namespace likeness::fitting

#pragma once
// One pass of multi-point direct manipulation (seed 002, equations 6–8, and Appendix A,
// equations 10–11): every data row asks for a change of the surface (or of a partial) at its
// parameter; each unknown moves by the weighted average of the per-row least-norm displacements.

#include <vector>

#include "core/types.h"
#include "spline/hierarchical_surface.h"

namespace likeness::fitting {

enum class BasisKind { Position, DerivativeU, DerivativeV };

// Accumulates one pass over a level's unknowns; reusable (its buffers keep their size).
class ScatteredUpdate {
  public:
    // Starts a pass over a level with `dofCount` unknowns.
    void begin(int dofCount);
    // Adds a row: at `row` the surface (kind Position) or a partial should change by `delta`;
    // `weight` > 0 weighs it against rows sharing unknowns.
    void add(const spline::DofStencil& row, BasisKind kind, const Vec3& delta, double weight);
    // The touched unknowns and their displacements; clears the buffers for the next pass.
    void finish(std::vector<int>& dofs, std::vector<Vec3>& displacements);
    // Adds the rows `other` gathered (over the same unknowns) to this pass and clears `other`.
    void absorb(ScatteredUpdate& other);

  private:
    std::vector<Vec3> numerator_;
    std::vector<double> denominator_;
    std::vector<int> touched_;
};

}  // namespace likeness::fitting

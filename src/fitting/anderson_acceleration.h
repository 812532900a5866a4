#pragma once
// Anderson acceleration (type II; Walker and Ni, SIAM J. Numer. Anal. 49, 2011) of a fixed-point
// iteration x <- x + f(x): after each pass, the pass's own move f and those of the last `depth` passes
// give an extra move that combines them, as GMRES would for a linear map. The last step of a scattered
// fit iterates passes of equations 6-8 (and 10-11) whose moves are affine in the control points, so the
// combination finds the interpolant in a handful of passes where plain passes need tens.

#include <deque>

#include <Eigen/Core>

namespace likeness::fitting {

class AndersonAcceleration {
  public:
    // `depth`: passes remembered (m). `regularisation`: Tikhonov term of the small least-squares
    // problem, relative to its largest diagonal entry.
    explicit AndersonAcceleration(int depth = 5, double regularisation = 1e-10);

    // `f`: what the pass just moved (x after the pass minus x before it). Entries may be added at the end
    // from one pass to the next (zero in the passes before). Returns the extra move to apply now, so that
    // x_next = x + f + returned (zero for the first pass after a reset).
    Eigen::VectorXd step(const Eigen::VectorXd& f);

    // Forgets the passes (after a pass that made things worse, or when the map changes).
    void reset();
    int remembered() const { return static_cast<int>(dF_.size()); }

  private:
    int depth_;
    double regularisation_;
    std::deque<Eigen::VectorXd> dF_, dX_;  // f_{i+1} - f_i and x_{i+1} - x_i, oldest first
    Eigen::VectorXd lastF_, lastStep_;     // f and x_{k+1} - x_k of the last pass
    bool hasLast_ = false;
};

}  // namespace likeness::fitting

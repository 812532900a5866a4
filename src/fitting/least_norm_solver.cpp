// Exact least-norm route: the minimum-norm displacement of a level's unknowns that meets every
// constraint row, the global counterpart of seed 002's per-point least-norm displacement (eq. 6).
#include "fitting/least_norm_solver.h"

namespace likeness::fitting {

bool LeastNormSolver::factorize(const Sparse& J, double relativeDamping) {
    J_ = J;
    rowForm_ = J.rows() <= J.cols();
    Sparse G = rowForm_ ? Sparse(J * J.transpose()) : Sparse(J.transpose() * J);
    double trace = 0.0;
    for (Eigen::Index i = 0; i < G.rows(); ++i) trace += G.coeff(i, i);
    const double lambda = relativeDamping * (G.rows() > 0 ? trace / static_cast<double>(G.rows()) : 1.0);
    Sparse I(G.rows(), G.cols());
    I.setIdentity();
    G += lambda * I;
    ldlt_.compute(G);
    ready_ = ldlt_.info() == Eigen::Success;
    return ready_;
}

Eigen::MatrixXd LeastNormSolver::solve(const Eigen::MatrixXd& rhs) const {
    if (rowForm_) {
        const Eigen::MatrixXd y = ldlt_.solve(rhs);
        return J_.transpose() * y;
    }
    const Eigen::MatrixXd b = J_.transpose() * rhs;
    return ldlt_.solve(b);
}

}  // namespace likeness::fitting

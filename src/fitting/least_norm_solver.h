#pragma once
// The smallest change x meeting J x = r, damped for conflicting rows:
//   x = J^T (J J^T + l I)^{-1} r = (J^T J + l I)^{-1} J^T r      (the two are equal),
// factorised once in whichever form is smaller, and reused for any number of right-hand sides.
// With more rows than unknowns this is the damped least-squares solution.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace likeness::fitting {

class LeastNormSolver {
public:
    using Sparse = Eigen::SparseMatrix<double>;

    // relativeDamping scales the mean diagonal of the normal matrix to give l.
    // Returns false when the factorisation fails.
    bool factorize(const Sparse& J, double relativeDamping);
    // rhs: rows(J) x k; returns cols(J) x k.
    Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;

    bool ready() const { return ready_; }
    bool rowForm() const { return rowForm_; }
    Eigen::Index unknowns() const { return J_.cols(); }

private:
    Sparse J_;
    bool rowForm_ = true;
    bool ready_ = false;
    Eigen::SimplicialLDLT<Sparse> ldlt_;
};

}  // namespace likeness::fitting

#include "fitting/anderson_acceleration.h"

#include <algorithm>

#include <Eigen/Dense>

namespace likeness::fitting {
namespace {

// `v` with zeros appended up to `n` entries (moves that started later).
Eigen::VectorXd padded(const Eigen::VectorXd& v, Eigen::Index n) {
    if (v.size() >= n) return v;
    Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
    out.head(v.size()) = v;
    return out;
}

}  // namespace

AndersonAcceleration::AndersonAcceleration(int depth, double regularisation)
    : depth_(std::max(depth, 1)), regularisation_(regularisation) {}

void AndersonAcceleration::reset() {
    dF_.clear();
    dX_.clear();
    hasLast_ = false;
}

Eigen::VectorXd AndersonAcceleration::step(const Eigen::VectorXd& f) {
    // Moves that started later than the remembered passes: every vector padded to the longest.
    const Eigen::Index n = std::max<Eigen::Index>(f.size(), hasLast_ ? lastF_.size() : 0);
    for (std::deque<Eigen::VectorXd>* history : {&dF_, &dX_})
        for (Eigen::VectorXd& v : *history)
            if (v.size() < n) v = padded(v, n);
    const Eigen::VectorXd fk = padded(f, n);
    if (hasLast_) {
        dF_.push_back(fk - padded(lastF_, n));
        dX_.push_back(padded(lastStep_, n));
        if (static_cast<int>(dF_.size()) > depth_) {
            dF_.pop_front();
            dX_.pop_front();
        }
    }
    Eigen::VectorXd extra = Eigen::VectorXd::Zero(n);
    const int m = static_cast<int>(dF_.size());
    if (m > 0) {
        // gamma = argmin |f - dF gamma|, by the normal equations of the m columns (m is small).
        Eigen::MatrixXd gram(m, m);
        Eigen::VectorXd rhs(m);
        for (int a = 0; a < m; ++a) {
            rhs[a] = dF_[a].dot(fk);
            for (int b = 0; b <= a; ++b) gram(a, b) = gram(b, a) = dF_[a].dot(dF_[b]);
        }
        const double scale = gram.diagonal().maxCoeff();
        if (scale > 0.0) {
            gram.diagonal().array() += regularisation_ * scale;
            const Eigen::VectorXd gamma = gram.ldlt().solve(rhs);
            for (int a = 0; a < m; ++a) extra -= gamma[a] * (dX_[a] + dF_[a]);
        }
    }
    lastF_ = fk;
    lastStep_ = fk + extra;
    hasLast_ = true;
    return extra;
}

}  // namespace likeness::fitting

// Seed 002, "Interpolation of dowels":
//   eq. 6  dp_{ij,k} = dq_k B_i(u_k) B_j(v_k) / sum_{l,m} (B_l(u_k) B_m(v_k))^2
//          (the least-norm displacement of the control points that moves point k by dq_k);
//   eq. 7  dp_{ij}   = sum_k W_{ij,k} dp_{ij,k};
//   eq. 8  W_{ij,k}  = (B_i(u_k) B_j(v_k))^2 / sum_k (B_i(u_k) B_j(v_k))^2.
// Appendix A, eq. 10–11: the same with dB_u/du B_v (and B_u dB_v/dv) in place of B_u B_v, to move
// the partials. The weights here are the unknowns' effective basis values (DofStencil), which on
// level 0 fold the crown closure into the basis, and each row may carry a weight w_k, entering
// eq. 8 as w_k (B B)^2.
#include "fitting/scattered_update.h"

namespace likeness::fitting {
namespace {

const std::array<double, 16>& basisOf(const spline::DofStencil& s, BasisKind kind) {
    switch (kind) {
        case BasisKind::DerivativeU:
            return s.wu;
        case BasisKind::DerivativeV:
            return s.wv;
        default:
            return s.w;
    }
}

}  // namespace

void ScatteredUpdate::begin(int dofCount) {
    if (numerator_.size() < static_cast<std::size_t>(dofCount)) {
        numerator_.resize(dofCount, Vec3::Zero());
        denominator_.resize(dofCount, 0.0);
    }
    touched_.clear();
}

void ScatteredUpdate::add(const spline::DofStencil& s, BasisKind kind, const Vec3& delta, double weight) {
    const auto& b = basisOf(s, kind);
    double sumSq = 0.0;
    for (int m = 0; m < s.count; ++m) sumSq += b[m] * b[m];
    if (sumSq <= 0.0) return;
    const Vec3 perUnit = delta / sumSq;  // eq. 6 without the basis factor
    for (int m = 0; m < s.count; ++m) {
        const double bb = b[m] * b[m];
        if (bb == 0.0) continue;
        const int a = s.dof[m];
        if (denominator_[a] == 0.0) touched_.push_back(a);
        numerator_[a] += (weight * bb * b[m]) * perUnit;  // W numerator times eq. 6
        denominator_[a] += weight * bb;                   // eq. 8 denominator
    }
}

void ScatteredUpdate::finish(std::vector<int>& dofs, std::vector<Vec3>& displacements) {
    dofs.assign(touched_.begin(), touched_.end());
    displacements.resize(dofs.size());
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        const int a = dofs[k];
        displacements[k] = numerator_[a] / denominator_[a];
        numerator_[a].setZero();
        denominator_[a] = 0.0;
    }
    touched_.clear();
}

void ScatteredUpdate::absorb(ScatteredUpdate& other) {
    for (int a : other.touched_) {
        if (denominator_[a] == 0.0) touched_.push_back(a);
        numerator_[a] += other.numerator_[a];
        denominator_[a] += other.denominator_[a];
        other.numerator_[a].setZero();
        other.denominator_[a] = 0.0;
    }
    other.touched_.clear();
}

}  // namespace likeness::fitting

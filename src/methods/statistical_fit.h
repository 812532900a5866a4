#pragma once
// The statistical fit before the exact fit: the mode weights w of a head model (head_modes.h) and the
// similarity T (rotation R, scale s, translation t) from the template frame to the skull that minimise
//   sum_i |T(A_i + B_i w) - y_i|² / sigma_i²  +  lambda |w|²,
// A_i the template's point and B_i its mode basis at constraint i's (u, v), y_i the tip, sigma_i its
// uncertainty (mm), lambda the prior's weight (1: the model's own N(0, 1) prior: the maximum a posteriori
// head). Alternates the two exact sub-problems, each of which lowers the objective: for T fixed, w solves
// (s² B^T W B + lambda I) w = s² B^T W (T^-1 y - A) (W = diag 1/sigma²); for w fixed, T is the weighted
// Umeyama similarity of the model points to the tips.
//
// The posterior covariance is the joint one of the weights and the similarity, linearised at the
// optimum: the parameters q = (w, rotation vector phi, translation t, log scale), the prior on w alone,
//   C = (J^T W J + diag(lambda I, 0))^-1,  J_i = [s R B_i, -[s R p_i]x, I, s R p_i],  p_i = A_i + B_i w.
// A point with template-frame position p and basis B then has, along the unit normal n (skull frame),
// the standard deviation sqrt(n^T J C J^T n) with J its own row block: the modes' share and the share of
// not knowing exactly where the head sits.

#include <vector>

#include <Eigen/Core>

#include "core/similarity_fit.h"
#include "core/types.h"

namespace likeness::methods {

struct StatisticalFitOptions {
    double priorWeight = 1.0;  // lambda
    int iterations = 50;
    double convergenceMm = 1e-5;  // stop when no model point moves more than this between iterations
};

// The model at the constraints, in the template frame.
struct ModelPoints {
    std::vector<Vec3> mean;                                   // A_i
    std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> basis;  // B_i, 3 x modes
    int modes() const { return basis.empty() ? 0 : static_cast<int>(basis.front().cols()); }
};

struct StatisticalFit {
    Eigen::VectorXd weights;
    Similarity transform;        // template frame -> skull, one scale
    Eigen::MatrixXd covariance;  // posterior covariance of (w, phi, t, log s): modes + 7 square
    int iterations = 0;
    bool converged = false;
    double rmsMm = 0.0;  // tips to their model points
    double chi2 = 0.0;   // sum of squared misfits over sigma²
    // The weights' block of the covariance.
    Eigen::MatrixXd weightCovariance() const;
    // The standard deviation along `normal` (skull frame, unit) of the point with template-frame
    // position `point` and basis `basis`.
    double normalSd(const Eigen::Matrix<double, 3, Eigen::Dynamic>& basis, const Vec3& point, const Vec3& normal) const;
};

// `start`: the similarity to begin from (the template's alignment). Throws Error for mismatched sizes, a
// sigma that is not positive, or fewer than three points.
StatisticalFit fitStatistical(const ModelPoints& model, const std::vector<Vec3>& targets,
                              const std::vector<double>& sigmas, const Similarity& start,
                              const StatisticalFitOptions& options = {});

}  // namespace likeness::methods

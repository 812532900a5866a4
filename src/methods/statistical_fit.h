#pragma once
// The statistical fit before the exact fit: the mode weights w of a head model (head_modes.h) and the
// similarity T (rotation R, scale s, translation t) from the template frame to the skull that minimise
//   sum_i r_i^T W_i r_i  +  lambda |w|²,   r_i = T(A_i + B_i w) - y_i,
// A_i the template's point and B_i its mode basis at constraint i's (u, v), y_i the tip, lambda the prior's
// weight (1: the model's own N(0, 1) prior: the maximum a posteriori head). W_i is the tip's inverse
// covariance: sigma_along (mm) along the dowel, the tip's own uncertainty, and sigma_across in the tangent
// plane, how far the template's point may lie beside the tip along the skin (a template landmark placed
// on the skin by eye; a point found along the dowel's line has no such tie and is free across). With
// sigma_across = sigma_along the misfit is the plain squared distance.
//
// Solved by Gauss-Newton on all parameters q = (w, rotation vector phi, translation t, log s) with step
// halving, from the start similarity and the weights that fit best for it.
//
// The posterior covariance is the joint one, linearised at the optimum:
//   C = (J^T W J + diag(lambda I, 0))^-1,  J_i = [s R B_i, -[s R p_i]x, I, s R p_i],  p_i = A_i + B_i w.
// A point with template-frame position p and basis B then has, along the unit normal n (skull frame), the
// standard deviation sqrt(n^T J C J^T n) with J its own row block: the modes' share and the share of not
// knowing exactly where the head sits.

#include <vector>

#include <Eigen/Core>

#include "core/similarity_fit.h"
#include "core/types.h"

namespace likeness::methods {

struct StatisticalFitOptions {
    double priorWeight = 1.0;  // lambda
    int iterations = 50;
    double convergenceMm = 1e-5;  // stop when a step moves no model point more than this
    bool covariance = true;       // also the posterior covariance (posteriorCovariance)
    // Robustness: a tip whose misfit exceeds this many of its SDs (sqrt(r^T W r)) is down-weighted by
    // huber / z (Huber's weight), in `robustRounds` refits; a dowel on a mis-segmented bone or a depth
    // measured to the wrong surface then pulls no harder than a tip this far off. 0: plain least squares.
    double huberSigmas = 3.0;
    int robustRounds = 3;
};

// A tip's uncertainty: one standard deviation along `direction` (unit, skull frame) and across it, mm. A
// zero direction makes it isotropic (alongMm).
struct TipNoise {
    double alongMm = 1.0;
    double acrossMm = 1.0;
    Vec3 direction = Vec3::Zero();
};

// The model at the constraints, in the template frame.
struct ModelPoints {
    std::vector<Vec3> mean;                                       // A_i
    std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> basis;  // B_i, 3 x modes
    int modes() const { return basis.empty() ? 0 : static_cast<int>(basis.front().cols()); }
};

struct StatisticalFit {
    Eigen::VectorXd weights;
    Similarity transform;        // template frame -> skull, one scale
    Eigen::MatrixXd covariance;  // posterior covariance of (w, phi, t, log s): modes + 7 square
    int iterations = 0;
    bool converged = false;
    double rmsMm = 0.0;            // tips to their model points
    double chi2 = 0.0;             // sum of r^T W r
    std::vector<double> misfitMm;  // per tip, |T(A + B w) - y|
    int downWeighted = 0;          // tips beyond huberSigmas at the end
    // The weights' block of the covariance.
    Eigen::MatrixXd weightCovariance() const;
    // The standard deviation along `normal` (skull frame, unit) of the point with template-frame
    // position `point` and basis `basis`.
    double normalSd(const Eigen::Matrix<double, 3, Eigen::Dynamic>& basis, const Vec3& point, const Vec3& normal) const;
};

// Isotropic noise of `sigma` mm for every tip.
std::vector<TipNoise> isotropicNoise(const std::vector<double>& sigma);

// The joint posterior covariance of (w, phi, t, log s) at `fit` (see above).
Eigen::MatrixXd posteriorCovariance(const ModelPoints& model, const StatisticalFit& fit,
                                    const std::vector<TipNoise>& noise, double priorWeight);

// `start`: the similarity to begin from (the template's alignment). Throws Error for mismatched sizes, an
// uncertainty that is not positive, or fewer than three points.
StatisticalFit fitStatistical(const ModelPoints& model, const std::vector<Vec3>& targets,
                              const std::vector<TipNoise>& noise, const Similarity& start,
                              const StatisticalFitOptions& options = {});

}  // namespace likeness::methods

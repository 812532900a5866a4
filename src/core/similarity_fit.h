#pragma once
// Least-squares similarity (rotation, scale, translation) between paired point sets: Umeyama's closed
// form (IEEE PAMI 13(4), 1991) for one isotropic scale; for per-axis scale, alternating Kabsch (rotation)
// and per-axis linear regression (scale, translation) from that start.

#include <span>

#include "core/types.h"

namespace likeness {

// y = R · diag(scale) · x + t, with R a rotation; scale per axis of the source frame.
struct Similarity {
    Mat3 rotation = Mat3::Identity();
    Vec3 scale = Vec3::Ones();
    Vec3 translation = Vec3::Zero();

    Vec3 apply(const Vec3& x) const { return rotation * scale.cwiseProduct(x) + translation; }
    // The linear part R · diag(scale).
    Mat3 linear() const { return rotation * scale.asDiagonal(); }
};

struct SimilarityFitOptions {
    bool anisotropic = false;  // per-axis scale instead of one scale
    bool allowScale = true;    // false: rigid (scale 1)
    int iterations = 30;       // alternations for the anisotropic case
};

// The transform minimising Σ w_i |T(source_i) − target_i|²; weights may be empty (all 1). Needs at least
// three non-collinear pairs (asserted on counts; degenerate sets give some minimiser).
Similarity fitSimilarity(std::span<const Vec3> source, std::span<const Vec3> target, std::span<const double> weights,
                         const SimilarityFitOptions& options = {});

}  // namespace likeness

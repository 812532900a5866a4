#pragma once
// Automatic initial weights, so that the artist edits instead of painting from nothing: each landmark's
// influence falls off with the distance over the surface from its vertex (geodesic_distance.h) to zero
// at its radius; where the regions overlap the weights are normalised to sum to one.

#include <span>

#include "growth/growth_landmark.h"
#include "growth/growth_weights.h"
#include "mesh/triangle_mesh.h"

namespace likeness::growth {

// f(t) of the relative distance t = d / radius in [0, 1]; f(0) = 1, f(1) = 0.
enum class Falloff {
    Wendland,  // (1 - t)^4 (4t + 1): C2, flat at the landmark and at the rim
    Smooth,    // 1 - 3t^2 + 2t^3 (smoothstep): C1
    Linear,    // 1 - t
    Gaussian,  // exp(-4.5 t^2), cut at t = 1 (about 1 %)
    Inverse,   // (1 - t)^2 / t^2: Shepard-like, unbounded at the landmark (its own weight wins there)
};

// Where the weights are scaled to sum to one over the landmarks.
enum class Normalisation {
    None,              // each landmark's falloff as it is
    WhereOverlapping,  // divided by max(1, Σ f): sums to 1 where the regions overlap enough, fades to 0 at the rims
    Everywhere,        // divided by Σ f wherever any landmark reaches: a partition of unity over the union
};

struct AutoWeightOptions {
    double radiusMm = 40.0;  // for landmarks without their own radius_mm
    Falloff falloff = Falloff::Wendland;
    Normalisation normalisation = Normalisation::WhereOverlapping;
    // Moving least squares with a linear basis instead of dividing by Σ f: the weights of a vertex are
    // f_l · [1 0 0 0] M⁻¹ [1, (x_l - x) / r], M = Σ f_l [1, (x_l - x) / r][1, (x_l - x) / r]ᵀ (+ a ridge on
    // the linear part), so that they sum to one AND reproduce any affine motion of the landmarks (uniform
    // growth, a shear) exactly where four or more landmarks in general position reach the vertex; they
    // may be negative or above one. `normalisation` is then ignored (a partition of unity where reached).
    bool linearPrecision = false;
    double ridge = 1e-3;          // of the linear part of M, relative to Σ f: Shepard-like where M is near singular
    double expansionShare = 0.0;  // the normalised weight w goes E = share · w, S = (1 - share) · w
    double minimumWeight = 1e-6;  // weights of smaller magnitude are not stored
};

// f(t) for t >= 0 (0 beyond 1).
double falloffWeight(Falloff falloff, double t);

// Weights for `landmarks` on `mesh`, one layer pair per landmark in order. O(Σ k log k) for the k
// vertices within each radius; landmarks run in parallel (TBB). Asserts the vertices are on the mesh.
GrowthWeights automaticWeights(const mesh::TriangleMesh& mesh, std::span<const GrowthLandmark> landmarks,
                               const AutoWeightOptions& options = {});

// "wendland" / "smooth" / "linear" / "gaussian" / "inverse" and back; parsing throws Error naming `context`.
std::string falloffName(Falloff falloff);
Falloff parseFalloff(const std::string& name, const std::string& context);

}  // namespace likeness::growth

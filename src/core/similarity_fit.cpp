// Umeyama, "Least-squares estimation of transformation parameters between two point patterns" (1991):
// R = U diag(1, 1, det(U Vᵀ)) Vᵀ from the SVD of the weighted cross-covariance, s = tr(D S) / σ²_x.
#include "core/similarity_fit.h"

#include <cassert>
#include <vector>

#include <Eigen/SVD>

namespace likeness {
namespace {

struct Moments {
    Vec3 meanX = Vec3::Zero(), meanY = Vec3::Zero();
    double total = 0;
};

Moments moments(std::span<const Vec3> x, std::span<const Vec3> y, std::span<const double> w) {
    Moments m;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double wi = w.empty() ? 1.0 : w[i];
        m.meanX += wi * x[i];
        m.meanY += wi * y[i];
        m.total += wi;
    }
    m.meanX /= m.total;
    m.meanY /= m.total;
    return m;
}

// Rotation (and isotropic scale) taking centred x to centred y.
Mat3 kabsch(std::span<const Vec3> x, std::span<const Vec3> y, std::span<const double> w, const Moments& m,
            double* scale) {
    Mat3 cov = Mat3::Zero();
    double varX = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double wi = w.empty() ? 1.0 : w[i];
        const Vec3 dx = x[i] - m.meanX, dy = y[i] - m.meanY;
        cov += wi * dy * dx.transpose();
        varX += wi * dx.squaredNorm();
    }
    Eigen::JacobiSVD<Mat3> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Vec3 d = Vec3::Ones();
    if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d.z() = -1;
    if (scale) *scale = varX > 0 ? svd.singularValues().dot(d) / varX : 1.0;
    return svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
}

}  // namespace

Similarity fitSimilarity(std::span<const Vec3> source, std::span<const Vec3> target, std::span<const double> weights,
                         const SimilarityFitOptions& options) {
    assert(source.size() == target.size() && source.size() >= 3);
    assert(weights.empty() || weights.size() == source.size());
    const Moments m = moments(source, target, weights);
    Similarity T;
    double s = 1.0;
    T.rotation = kabsch(source, target, weights, m, options.allowScale ? &s : nullptr);
    T.scale = Vec3::Constant(options.allowScale ? s : 1.0);
    if (options.allowScale && options.anisotropic) {
        std::vector<Vec3> scaled(source.size());
        for (int it = 0; it < options.iterations; ++it) {
            // Scale per source axis with R fixed: regress (Rᵀ (y − ȳ))_k on (x − x̄)_k.
            Vec3 num = Vec3::Zero(), den = Vec3::Zero();
            for (std::size_t i = 0; i < source.size(); ++i) {
                const double wi = weights.empty() ? 1.0 : weights[i];
                const Vec3 dx = source[i] - m.meanX;
                const Vec3 dy = T.rotation.transpose() * (target[i] - m.meanY);
                num += wi * dx.cwiseProduct(dy);
                den += wi * dx.cwiseProduct(dx);
            }
            for (int k = 0; k < 3; ++k) T.scale[k] = den[k] > 0 ? num[k] / den[k] : T.scale[k];
            // Rotation with the scale fixed.
            for (std::size_t i = 0; i < source.size(); ++i) scaled[i] = T.scale.cwiseProduct(source[i]);
            const Moments ms = moments(scaled, target, weights);
            T.rotation = kabsch(scaled, target, weights, ms, nullptr);
        }
    }
    T.translation = m.meanY - T.rotation * T.scale.cwiseProduct(m.meanX);
    return T;
}

}  // namespace likeness

#include "methods/statistical_fit.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "core/error.h"

namespace likeness::methods {
namespace {

double meanScale(const Similarity& t) { return std::cbrt(t.scale.x() * t.scale.y() * t.scale.z()); }

// The normal matrix s² B^T W B + lambda I and its right-hand side for T fixed.
void weightSystem(const ModelPoints& m, const std::vector<Vec3>& y, const std::vector<double>& sigma,
                  const Similarity& t, double lambda, Eigen::MatrixXd& H, Eigen::VectorXd& g) {
    const int K = m.modes();
    const double s = meanScale(t);
    H = lambda * Eigen::MatrixXd::Identity(K, K);
    g = Eigen::VectorXd::Zero(K);
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double w = s * s / (sigma[i] * sigma[i]);
        const Vec3 local = t.rotation.transpose() * (y[i] - t.translation) / s;
        H.noalias() += w * m.basis[i].transpose() * m.basis[i];
        g.noalias() += w * m.basis[i].transpose() * (local - m.mean[i]);
    }
}

std::vector<Vec3> modelAt(const ModelPoints& m, const Eigen::VectorXd& w) {
    std::vector<Vec3> p(m.mean.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = m.mean[i] + (w.size() ? Vec3(m.basis[i] * w) : Vec3::Zero());
    return p;
}

Mat3 cross(const Vec3& a) {
    Mat3 m;
    m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return m;
}

// The 3 x (K + 7) derivative of the skull-frame point T(p) with respect to (w, phi, t, log s).
Eigen::MatrixXd pointJacobian(const Eigen::Matrix<double, 3, Eigen::Dynamic>& basis, const Vec3& p,
                              const Similarity& t) {
    const int K = static_cast<int>(basis.cols());
    const double s = meanScale(t);
    const Vec3 q = s * (t.rotation * p);
    Eigen::MatrixXd J(3, K + 7);
    J.leftCols(K) = s * t.rotation * basis;
    J.block<3, 3>(0, K) = -cross(q);
    J.block<3, 3>(0, K + 3) = Mat3::Identity();
    J.col(K + 6) = q;
    return J;
}

Eigen::MatrixXd jointCovariance(const ModelPoints& m, const std::vector<Vec3>& points,
                                const std::vector<double>& sigma, const Similarity& t, double lambda) {
    const int K = m.modes();
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(K + 7, K + 7);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::MatrixXd J = pointJacobian(m.basis[i], points[i], t);
        H.noalias() += J.transpose() * J / (sigma[i] * sigma[i]);
    }
    H.topLeftCorner(K, K) += lambda * Eigen::MatrixXd::Identity(K, K);
    return H.ldlt().solve(Eigen::MatrixXd::Identity(K + 7, K + 7));
}

}  // namespace

Eigen::MatrixXd StatisticalFit::weightCovariance() const {
    const long K = weights.size();
    return covariance.size() ? Eigen::MatrixXd(covariance.topLeftCorner(K, K)) : Eigen::MatrixXd();
}

double StatisticalFit::normalSd(const Eigen::Matrix<double, 3, Eigen::Dynamic>& basis, const Vec3& point,
                                const Vec3& normal) const {
    if (covariance.size() == 0) return 0.0;
    const Eigen::VectorXd g = pointJacobian(basis, point, transform).transpose() * normal;
    return std::sqrt(std::max(0.0, g.dot(covariance * g)));
}

StatisticalFit fitStatistical(const ModelPoints& m, const std::vector<Vec3>& y, const std::vector<double>& sigma,
                              const Similarity& start, const StatisticalFitOptions& o) {
    if (m.mean.size() != y.size() || m.basis.size() != y.size() || sigma.size() != y.size())
        throw Error("statistical fit: " + std::to_string(m.mean.size()) + " model points, " +
                    std::to_string(y.size()) + " tips and " + std::to_string(sigma.size()) + " uncertainties");
    if (y.size() < 3) throw Error("statistical fit: needs three tips, got " + std::to_string(y.size()));
    for (std::size_t i = 0; i < sigma.size(); ++i)
        if (!(sigma[i] > 0.0) || !std::isfinite(sigma[i]))
            throw Error("statistical fit: tip " + std::to_string(i) + " has uncertainty " + std::to_string(sigma[i]) +
                        " mm (must be positive)");
    const int K = m.modes();
    StatisticalFit fit;
    fit.transform = start;
    const double s0 = meanScale(start);
    fit.transform.scale = Vec3::Constant(s0);
    fit.weights = Eigen::VectorXd::Zero(K);
    std::vector<double> weights(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) weights[i] = 1.0 / (sigma[i] * sigma[i]);
    std::vector<Vec3> points = modelAt(m, fit.weights);
    Eigen::MatrixXd H;
    Eigen::VectorXd g;
    for (fit.iterations = 1; fit.iterations <= o.iterations; ++fit.iterations) {
        if (K > 0) {
            weightSystem(m, y, sigma, fit.transform, o.priorWeight, H, g);
            fit.weights = H.llt().solve(g);
        }
        const std::vector<Vec3> next = modelAt(m, fit.weights);
        fit.transform = fitSimilarity(next, y, weights);
        double moved = 0.0;
        for (std::size_t i = 0; i < next.size(); ++i) moved = std::max(moved, (next[i] - points[i]).norm());
        points = next;
        if (K == 0 || moved * meanScale(fit.transform) < o.convergenceMm) {
            fit.converged = true;
            break;
        }
    }
    fit.iterations = std::min(fit.iterations, o.iterations);
    fit.covariance = jointCovariance(m, points, sigma, fit.transform, o.priorWeight);
    double sq = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double r2 = (fit.transform.apply(points[i]) - y[i]).squaredNorm();
        sq += r2;
        fit.chi2 += r2 * weights[i];
    }
    fit.rmsMm = std::sqrt(sq / static_cast<double>(y.size()));
    return fit;
}

}  // namespace likeness::methods

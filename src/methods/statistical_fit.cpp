#include "methods/statistical_fit.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "core/error.h"

namespace likeness::methods {
namespace {

double meanScale(const Similarity& t) { return std::cbrt(t.scale.x() * t.scale.y() * t.scale.z()); }

Mat3 cross(const Vec3& a) {
    Mat3 m;
    m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return m;
}

// W = a I + b n n^T: a = 1 / across², b = 1 / along² - a (the direction's share).
struct Weight {
    double a = 1.0, b = 0.0;
    Vec3 n = Vec3::Zero();
    Vec3 apply(const Vec3& v) const { return a * v + b * n.dot(v) * n; }
};

std::vector<Weight> weightsOf(const std::vector<TipNoise>& noise) {
    std::vector<Weight> w;
    for (const TipNoise& t : noise) {
        const bool directed = t.direction.squaredNorm() > 0.0;
        const double across = directed ? t.acrossMm : t.alongMm;
        Weight x;
        x.a = 1.0 / (across * across);
        x.b = directed ? 1.0 / (t.alongMm * t.alongMm) - x.a : 0.0;
        x.n = directed ? t.direction.normalized() : Vec3::Zero();
        w.push_back(x);
    }
    return w;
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

// sum_i a_i B_i^T B_i: the rotation-free part of the weights' normal matrix.
Eigen::MatrixXd isotropicGram(const ModelPoints& m, const std::vector<Weight>& w) {
    const int K = m.modes();
    Eigen::MatrixXd stacked(3 * m.basis.size(), K);
    for (std::size_t i = 0; i < m.basis.size(); ++i) stacked.middleRows(3 * i, 3) = std::sqrt(w[i].a) * m.basis[i];
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(K, K);
    G.selfadjointView<Eigen::Lower>().rankUpdate(stacked.transpose());
    return G.selfadjointView<Eigen::Lower>();
}

std::vector<Vec3> modelAt(const ModelPoints& m, const Eigen::VectorXd& w) {
    std::vector<Vec3> p(m.mean.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = m.mean[i] + (w.size() ? Vec3(m.basis[i] * w) : Vec3::Zero());
    return p;
}

double objective(const ModelPoints& m, const std::vector<Vec3>& y, const std::vector<Weight>& W,
                 const Eigen::VectorXd& w, const Similarity& t, double lambda) {
    const std::vector<Vec3> p = modelAt(m, w);
    double f = lambda * w.squaredNorm();
    for (std::size_t i = 0; i < y.size(); ++i) {
        const Vec3 r = t.apply(p[i]) - y[i];
        f += r.dot(W[i].apply(r));
    }
    return f;
}

// The Gauss-Newton normal matrix (with the prior) and half the objective's gradient. The weights' block is
// s² (G + sum_i b_i g_i g_i^T) + lambda I, g_i = B_i^T R^T n_i.
void gaussNewtonSystem(const ModelPoints& m, const std::vector<Vec3>& y, const std::vector<Weight>& W,
                       const Eigen::VectorXd& w, const Similarity& t, double lambda, const Eigen::MatrixXd& G,
                       Eigen::MatrixXd& H, Eigen::VectorXd& grad) {
    const int K = m.modes();
    const double s = meanScale(t);
    H = Eigen::MatrixXd::Zero(K + 7, K + 7);
    grad = Eigen::VectorXd::Zero(K + 7);
    Eigen::MatrixXd Hww = K > 0 ? G : Eigen::MatrixXd();
    Eigen::Matrix<double, 3, 7> Js;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const Vec3 p = m.mean[i] + (K ? Vec3(m.basis[i] * w) : Vec3::Zero());
        const Vec3 q = s * (t.rotation * p);
        const Vec3 r = q + t.translation - y[i];
        Js.leftCols<3>() = -cross(q);
        Js.middleCols<3>(3) = Mat3::Identity();
        Js.col(6) = q;
        Eigen::Matrix<double, 3, 7> WJ;
        for (int c = 0; c < 7; ++c) WJ.col(c) = W[i].apply(Js.col(c));
        const Vec3 Wr = W[i].apply(r);
        H.bottomRightCorner<7, 7>().noalias() += Js.transpose() * WJ;
        grad.tail<7>().noalias() += Js.transpose() * Wr;
        if (K > 0) {
            // (s R B)^T W J = s B^T (R^T W J), and (s R B)^T W r = s B^T (R^T W r).
            const Eigen::Matrix<double, 3, 7> local = t.rotation.transpose() * WJ;
            H.topRightCorner(K, 7).noalias() += s * m.basis[i].transpose() * local;
            grad.head(K).noalias() += s * m.basis[i].transpose() * (t.rotation.transpose() * Wr);
            if (W[i].b != 0.0) {
                const Eigen::VectorXd g = m.basis[i].transpose() * (t.rotation.transpose() * W[i].n);
                Hww.selfadjointView<Eigen::Lower>().rankUpdate(g, W[i].b);
            }
        }
    }
    if (K > 0) {
        H.topLeftCorner(K, K) = s * s * Eigen::MatrixXd(Hww.selfadjointView<Eigen::Lower>());
        H.topLeftCorner(K, K) += lambda * Eigen::MatrixXd::Identity(K, K);
        H.bottomLeftCorner(7, K) = H.topRightCorner(K, 7).transpose();
        grad.head(K) += lambda * w;
    }
}

Similarity stepped(const Similarity& t, const Eigen::VectorXd& delta, int K) {
    Similarity n = t;
    const Vec3 phi = delta.segment<3>(K);
    if (phi.norm() > 0) n.rotation = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix() * t.rotation;
    n.translation = t.translation + delta.segment<3>(K + 3);
    n.scale = t.scale * std::exp(delta[K + 6]);
    return n;
}

// The largest move of a model point a step gives (bounded from the parameters), mm.
double stepSizeMm(const ModelPoints& m, const Eigen::VectorXd& delta, const Similarity& t, double radius) {
    const int K = m.modes();
    double wMove = 0.0;
    if (K > 0)
        for (const auto& b : m.basis) wMove = std::max(wMove, (b * delta.head(K)).norm());
    return meanScale(t) * (wMove + radius * (delta.segment<3>(K).norm() + std::abs(delta[K + 6]))) +
           delta.segment<3>(K + 3).norm();
}

// Gauss-Newton with step halving from fit's weights and transform.
void gaussNewton(const ModelPoints& m, const std::vector<Vec3>& y, const std::vector<Weight>& W, double radius,
                 const StatisticalFitOptions& o, const Eigen::MatrixXd& G, StatisticalFit& fit) {
    const int K = m.modes();
    double current = objective(m, y, W, fit.weights, fit.transform, o.priorWeight);
    Eigen::MatrixXd H;
    Eigen::VectorXd grad;
    fit.converged = false;
    for (fit.iterations = 1; fit.iterations <= o.iterations; ++fit.iterations) {
        gaussNewtonSystem(m, y, W, fit.weights, fit.transform, o.priorWeight, G, H, grad);
        const Eigen::VectorXd delta = -H.ldlt().solve(grad);
        double step = 1.0;
        bool improved = false;
        for (int halving = 0; halving < 8 && !improved; ++halving, step *= 0.5) {
            const Eigen::VectorXd d = step * delta;
            const Eigen::VectorXd w = fit.weights + d.head(K);
            const Similarity t = stepped(fit.transform, d, K);
            const double next = objective(m, y, W, w, t, o.priorWeight);
            if (next <= current) {
                improved = true;
                current = next;
                fit.weights = w;
                fit.transform = t;
            }
        }
        const double moveMm = stepSizeMm(m, delta, fit.transform, radius);
        if (!improved || moveMm < o.convergenceMm) {
            fit.converged = improved || moveMm < 10.0 * o.convergenceMm;
            break;
        }
    }
    fit.iterations = std::min(fit.iterations, o.iterations);
}

void checkInput(const ModelPoints& m, const std::vector<Vec3>& y, const std::vector<TipNoise>& noise) {
    if (m.mean.size() != y.size() || m.basis.size() != y.size() || noise.size() != y.size())
        throw Error("statistical fit: " + std::to_string(m.mean.size()) + " model points, " +
                    std::to_string(y.size()) + " tips and " + std::to_string(noise.size()) + " uncertainties");
    if (y.size() < 3) throw Error("statistical fit: needs three tips, got " + std::to_string(y.size()));
    for (std::size_t i = 0; i < noise.size(); ++i)
        for (double v : {noise[i].alongMm, noise[i].acrossMm})
            if (!(v > 0.0) || !std::isfinite(v))
                throw Error("statistical fit: tip " + std::to_string(i) + " has uncertainty " + std::to_string(v) +
                            " mm (must be positive)");
}

}  // namespace

std::vector<TipNoise> isotropicNoise(const std::vector<double>& sigma) {
    std::vector<TipNoise> n;
    for (double s : sigma) n.push_back({s, s, Vec3::Zero()});
    return n;
}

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

Eigen::MatrixXd posteriorCovariance(const ModelPoints& m, const StatisticalFit& fit, const std::vector<TipNoise>& noise,
                                    double priorWeight) {
    const int K = m.modes();
    if (K == 0) return {};
    const std::vector<Weight> W = weightsOf(noise);
    Eigen::MatrixXd H;
    Eigen::VectorXd grad;
    gaussNewtonSystem(m, std::vector<Vec3>(m.mean.size(), Vec3::Zero()), W, fit.weights, fit.transform, priorWeight,
                      isotropicGram(m, W), H, grad);
    return H.ldlt().solve(Eigen::MatrixXd::Identity(K + 7, K + 7));
}

StatisticalFit fitStatistical(const ModelPoints& m, const std::vector<Vec3>& y, const std::vector<TipNoise>& noise,
                              const Similarity& start, const StatisticalFitOptions& o) {
    checkInput(m, y, noise);
    const int K = m.modes();
    const std::vector<Weight> W = weightsOf(noise);
    StatisticalFit fit;
    fit.transform = start;
    fit.transform.scale = Vec3::Constant(meanScale(start));
    fit.weights = Eigen::VectorXd::Zero(K);
    Eigen::MatrixXd G;
    double radius = 0.0;  // the model's extent, for the step's size in mm
    for (const Vec3& p : m.mean) radius = std::max(radius, p.norm());
    std::vector<Weight> robust = W;
    int iterations = 0;
    for (int round = 0; round <= std::max(0, o.robustRounds); ++round) {
        if (round > 0) {
            if (o.huberSigmas <= 0.0) break;
            fit.downWeighted = 0;
            const std::vector<Vec3> p = modelAt(m, fit.weights);
            for (std::size_t i = 0; i < y.size(); ++i) {
                const Vec3 r = fit.transform.apply(p[i]) - y[i];
                const double z = std::sqrt(r.dot(W[i].apply(r)));
                const double scale = z > o.huberSigmas ? o.huberSigmas / z : 1.0;
                fit.downWeighted += scale < 1.0;
                robust[i] = W[i];
                robust[i].a *= scale;
                robust[i].b *= scale;
            }
        }
        G = K > 0 ? isotropicGram(m, robust) : Eigen::MatrixXd();
        gaussNewton(m, y, robust, radius, o, G, fit);
        iterations += fit.iterations;
    }
    fit.iterations = iterations;
    if (o.covariance && K > 0) {
        Eigen::MatrixXd H;
        Eigen::VectorXd grad;
        gaussNewtonSystem(m, y, robust, fit.weights, fit.transform, o.priorWeight, isotropicGram(m, robust), H, grad);
        fit.covariance = H.ldlt().solve(Eigen::MatrixXd::Identity(K + 7, K + 7));
    }
    const std::vector<Vec3> points = modelAt(m, fit.weights);
    double sq = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const Vec3 r = fit.transform.apply(points[i]) - y[i];
        sq += r.squaredNorm();
        fit.chi2 += r.dot(W[i].apply(r));
        fit.misfitMm.push_back(r.norm());
    }
    fit.rmsMm = std::sqrt(sq / static_cast<double>(y.size()));
    return fit;
}

}  // namespace likeness::methods

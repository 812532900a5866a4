// The mid-sagittal plane by reflective symmetry, as a reflection ICP (the orientation step of seed 000's
// automatic placement, section III.A). Skull vertices p are reflected through the current plane, the closest
// skull point q of each reflection is found, pairs farther than kOutlierFactor × the median distance (at least
// kMinOutlierLimitMm) are dropped, and the plane is refitted from the pairs: its normal the dominant direction
// of Σ (p − q)(p − q)ᵀ, its offset the mean of n · (p + q) / 2. A few iterations from the bounding-box centre.
#include "forensic/skull_symmetry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/error.h"

namespace likeness::forensic {
namespace {

// A pair is kept when its distance is within this many times the median pair distance: drops the asymmetric
// parts (a broken or missing piece, the mandible off centre) as an M-estimator would. Tuned by looking at the
// fit on the development skulls (mean-skull-skin, cthead, the CGAL sample skull).
constexpr double kOutlierFactor = 2.5;
// The limit is at least this, mm: a voxel skull has many exactly symmetric pairs and a median distance of
// zero, which would drop every pair that is not exact.
constexpr double kMinOutlierLimitMm = 1.0;
// Fewer kept pairs than this leave the plane undetermined (three would fix it; ten give some redundancy).
constexpr int kMinPairs = 10;

}  // namespace

SymmetryPlane fitSymmetryPlane(const SkullModel& skull, const AnatomicalFrame& initial,
                               const SymmetryPlaneOptions& options) {
    Mat3 R = initial.rotation;
    Vec3 t = initial.translation;
    const auto toLocal = [&](const Vec3& p) -> Vec3 { return R * p + t; };
    const auto toSkull = [&](const Vec3& q) -> Vec3 { return R.transpose() * (q - t); };
    const auto& V = skull.mesh().positions;
    const std::size_t stride = std::max<std::size_t>(1, V.size() / std::max(1, options.samples));
    std::vector<Vec3> sample;
    for (std::size_t i = 0; i < V.size(); i += stride) sample.push_back(V[i]);
    {  // start at the bounding-box centre in x
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const Vec3& p : sample) {
            const double x = toLocal(p).x();
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        t.x() -= 0.5 * (lo + hi);
    }
    double rms = 0.0;
    for (int it = 0; it < options.iterations; ++it) {
        std::vector<Vec3> P, Q;
        std::vector<double> d;
        for (const Vec3& s : sample) {
            const Vec3 p = toLocal(s);
            const Vec3 r(-p.x(), p.y(), p.z());
            const Vec3 q = toLocal(skull.scene().closestPoint(toSkull(r)).point);
            P.push_back(p);
            Q.push_back(q);
            d.push_back((q - r).norm());
        }
        std::vector<double> sorted = d;
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
        const double limit = std::max(kOutlierFactor * sorted[sorted.size() / 2], kMinOutlierLimitMm);
        Mat3 S = Mat3::Zero();
        double sum2 = 0.0;
        int kept = 0;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (d[i] > limit) continue;
            const Vec3 e = P[i] - Q[i];
            S += e * e.transpose();
            sum2 += d[i] * d[i];
            ++kept;
        }
        if (kept < kMinPairs) throw Error("mid-sagittal plane: too few symmetric vertex pairs");
        rms = std::sqrt(sum2 / kept);
        Eigen::SelfAdjointEigenSolver<Mat3> eig(S);
        Vec3 n = eig.eigenvectors().col(2);
        if (n.x() < 0) n = -n;
        double c = 0.0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (d[i] <= limit) c += n.dot(0.5 * (P[i] + Q[i]));
        c /= kept;
        const Vec3 ey = (Vec3::UnitY() - Vec3::UnitY().dot(n) * n).normalized();
        Mat3 Rn;
        Rn.row(0) = n.transpose();
        Rn.row(1) = ey.transpose();
        Rn.row(2) = n.cross(ey).transpose();
        R = Rn * R;
        t = Rn * (t - c * n);
    }
    SymmetryPlane plane;
    plane.frame.rotation = R;
    plane.frame.translation = t;
    plane.normal = R.row(0).transpose();
    plane.offsetMm = -t.x();
    plane.rmsMm = rms;
    return plane;
}

}  // namespace likeness::forensic

// The targets solve  min |y - x|²  subject to  |y_a - y_b| = D_ab  for the atlas pairs (a, b). With J the
// constraint Jacobian at y and c(y) the residuals, each Gauss-Newton step puts y on the linearised
// constraints at the least distance from x: y <- x + Jᵀ (J Jᵀ)⁺ (J (y - x) - c(y)); at convergence
// y - x lies in the row space of J, the first-order condition of the minimum. Where the scaled
// distances are inconsistent (they need not fit one child's geometry) the result is a least-squares
// compromise, reported as not converged with its largest residual.
#include "growth/atlas_targets.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/similarity_fit.h"

namespace likeness::growth {
namespace {

// Side of a landmark name matching atlas landmark `l`: 0 midline, 1 left, 2 right; -1 no match.
int matchSide(const AtlasLandmark& l, const std::string& name) {
    if (name == l.name) return 0;
    if (l.bilateral && name == l.name + "-l") return 1;
    if (l.bilateral && name == l.name + "-r") return 2;
    return -1;
}

}  // namespace

AtlasTargets atlasTargets(const GrowthAtlas& atlas, std::span<const std::string> names, std::span<const Vec3> positions,
                          const AtlasTargetOptions& options) {
    AtlasTargets result;
    result.positions.assign(positions.begin(), positions.end());
    result.driven.assign(names.size(), 0);
    for (const AtlasMeasure& m : atlas.distances) {
        const AtlasLandmark* la = atlas.landmark(m.landmarks[0]);
        const AtlasLandmark* lb = atlas.landmark(m.landmarks[1]);
        std::vector<std::pair<int, int>> sideA, sideB;  // (landmark index, side)
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (const int s = matchSide(*la, names[i]); s >= 0) sideA.emplace_back(static_cast<int>(i), s);
            if (const int s = matchSide(*lb, names[i]); s >= 0) sideB.emplace_back(static_cast<int>(i), s);
        }
        if (sideA.empty() || sideB.empty()) continue;
        const double ratio = atlasMean(m, options.sex, options.toAge) / atlasMean(m, options.sex, options.fromAge);
        for (const auto& [a, sa] : sideA)
            for (const auto& [b, sb] : sideB) {
                if (a == b || (sa != 0 && sb != 0 && sa != sb)) continue;
                AtlasPair p;
                p.measure = m.code;
                p.a = a;
                p.b = b;
                p.ratio = ratio;
                p.measuredMm = (positions[static_cast<std::size_t>(a)] - positions[static_cast<std::size_t>(b)]).norm();
                p.targetMm = p.measuredMm * ratio;
                result.pairs.push_back(p);
                result.driven[static_cast<std::size_t>(a)] = result.driven[static_cast<std::size_t>(b)] = 1;
            }
    }
    if (result.pairs.empty()) {
        std::string known;
        for (const AtlasLandmark& l : atlas.landmarks)
            known += (known.empty() ? "" : ", ") + l.name + (l.bilateral ? "(-l/-r)" : "");
        throw Error("atlas " + atlas.id + ": no atlas distance joins two of the landmarks (the atlas names: " + known +
                    ")");
    }

    const std::size_t m = names.size(), k = result.pairs.size();
    Eigen::VectorXd x(3 * m), y(3 * m);
    for (std::size_t i = 0; i < m; ++i) x.segment<3>(3 * static_cast<Eigen::Index>(i)) = positions[i];
    y = x;
    Eigen::MatrixXd J(k, 3 * m);
    Eigen::VectorXd c(k);
    const auto evaluate = [&] {
        J.setZero();
        double worst = 0.0;
        for (std::size_t r = 0; r < k; ++r) {
            const AtlasPair& p = result.pairs[r];
            const Vec3 d = y.segment<3>(3 * p.a) - y.segment<3>(3 * p.b);
            const double len = d.norm();
            c[static_cast<Eigen::Index>(r)] = len - p.targetMm;
            worst = std::max(worst, std::abs(c[static_cast<Eigen::Index>(r)]));
            const Vec3 u = len > 0.0 ? Vec3(d / len) : Vec3::UnitX();
            J.block<1, 3>(static_cast<Eigen::Index>(r), 3 * p.a) = u.transpose();
            J.block<1, 3>(static_cast<Eigen::Index>(r), 3 * p.b) = -u.transpose();
        }
        return worst;
    };
    double worst = evaluate();
    double merit = c.squaredNorm();
    // Levenberg-Marquardt damping of J Jᵀ keeps the steps bounded where the pairs are nearly dependent
    // (three landmarks almost in a line) and settles on a least-squares compromise where the scaled
    // distances cannot all be met; it vanishes as the steps succeed, leaving the exact projection.
    double damping = 1e-9;
    // Iterate until the distances are met and y stops moving (then y - x is in the row space of J at y).
    double step = std::numeric_limits<double>::infinity();
    for (int it = 0; it < options.maxIterations && (worst > options.toleranceMm || step > 1e-9) && damping < 1e12;
         ++it) {
        result.iterations = it + 1;
        const Eigen::VectorXd yPrevious = y, cPrevious = c;
        const Eigen::MatrixXd JPrevious = J;
        Eigen::MatrixXd JJt = J * J.transpose();
        JJt.diagonal().array() += damping;
        const Eigen::VectorXd lambda = JJt.ldlt().solve(J * (y - x) - c);
        y = x + J.transpose() * lambda;
        const double tryWorst = evaluate();
        if (c.squaredNorm() < merit || tryWorst <= options.toleranceMm) {
            step = (y - yPrevious).norm();
            merit = c.squaredNorm();
            worst = tryWorst;
            damping = std::max(damping * 0.1, 1e-12);
        } else {
            y = yPrevious;
            c = cPrevious;
            J = JPrevious;
            damping *= 10.0;
        }
    }
    result.converged = worst <= options.toleranceMm;
    result.maxResidualMm = worst;
    for (std::size_t i = 0; i < m; ++i) result.positions[i] = y.segment<3>(3 * static_cast<Eigen::Index>(i));
    for (AtlasPair& p : result.pairs)
        p.achievedMm =
            (result.positions[static_cast<std::size_t>(p.a)] - result.positions[static_cast<std::size_t>(p.b)]).norm();
    return result;
}

AtlasGrowth atlasGrowthVectors(const GrowthAtlas& atlas, std::span<const GrowthLandmark> landmarks,
                               std::span<const Vec3> positions, const AtlasTargetOptions& options,
                               Interpolation interpolation) {
    std::vector<std::string> names;
    for (const GrowthLandmark& l : landmarks) names.push_back(l.name);
    AtlasGrowth g;
    g.targets = atlasTargets(atlas, names, positions, options);
    g.deltas.resize(landmarks.size());
    g.sources.resize(landmarks.size());
    std::vector<Vec3> from, to;
    std::vector<std::string> needSimilarity;
    for (std::size_t i = 0; i < landmarks.size(); ++i) {
        if (g.targets.driven[i]) {
            g.sources[i] = GrowthSource::Atlas;
            g.deltas[i] = g.targets.positions[i] - positions[i];
            from.push_back(positions[i]);
            to.push_back(g.targets.positions[i]);
        } else if (landmarks[i].keyframes.size() >= 2 && coversAges(landmarks[i], options.fromAge, options.toAge)) {
            g.sources[i] = GrowthSource::Keyframes;
            g.deltas[i] = growthVector(landmarks[i], options.fromAge, options.toAge, interpolation);
        } else {
            g.sources[i] = GrowthSource::Similarity;
            needSimilarity.push_back(landmarks[i].name);
        }
    }
    if (needSimilarity.empty()) return g;
    double spread = 0.0;
    for (std::size_t a = 1; a < from.size(); ++a)
        for (std::size_t b = a + 1; b < from.size(); ++b)
            spread = std::max(spread, (from[a] - from[0]).cross(from[b] - from[0]).norm());
    if (from.size() < 3 || spread < 1.0) {
        std::string list;
        for (const std::string& n : needSimilarity) list += (list.empty() ? "" : ", ") + n;
        throw Error(
            "the atlas drives " + std::to_string(from.size()) +
            " landmarks, too few (or in a line) to carry the others; give keyframes covering both ages for: " + list);
    }
    const Similarity T = fitSimilarity(from, to, {});
    g.similarityScale = T.scale.x();
    for (std::size_t i = 0; i < landmarks.size(); ++i)
        if (g.sources[i] == GrowthSource::Similarity) g.deltas[i] = T.apply(positions[i]) - positions[i];
    return g;
}

}  // namespace likeness::growth

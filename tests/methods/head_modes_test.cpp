#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/error.h"
#include "forensic/forensic_fixtures.h"
#include "methods/head_modes.h"
#include "methods/statistical_fit.h"
#include "spline/tessellate.h"

using namespace likeness;
using namespace likeness::methods;

namespace {

// Three levels of the analytic head, so that every kind of unknown carries a mode.
spline::HierarchicalSurface threeLevelHead() {
    spline::HierarchicalSurface h = likeness::testing::analyticHead();
    h.refineAll(1);
    return h;
}

// K smooth random modes: every unknown of level 0 moves by N(0, 2 mm) per axis, level 1 by N(0, 0.5 mm),
// level 2 by N(0, 0.1 mm).
HeadModes randomModes(const spline::HierarchicalSurface& h, int K, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<int> dofs;
    for (int l = 0; l < h.levelCount(); ++l) dofs.push_back(h.dofCount(l));
    long total = 0;
    for (int d : dofs) total += d;
    Eigen::MatrixXd basis(3 * total, K);
    const double scale[3] = {2.0, 0.5, 0.1};
    for (int k = 0; k < K; ++k) {
        long row = 0;
        for (int l = 0; l < h.levelCount(); ++l)
            for (int j = 0; j < 3 * dofs[l]; ++j) basis(row++, k) = scale[l] * n(rng);
    }
    return HeadModes(dofs, basis);
}

std::vector<Vec2> facePoints() {
    std::vector<Vec2> uv;
    for (int i = 0; i < 13; ++i)
        for (int j = 0; j < 8; ++j) uv.emplace_back(0.3 + 0.4 * i / 12.0, 0.3 + 0.5 * j / 7.0);
    for (int i = 0; i < 24; ++i) uv.emplace_back(i / 24.0, 0.9);
    return uv;
}

ModelPoints modelAt(const spline::HierarchicalSurface& h, const HeadModes& modes, const std::vector<Vec2>& uvs) {
    ModelPoints m;
    for (const Vec2& uv : uvs) {
        m.mean.push_back(h.evaluate(uv.x(), uv.y()).position);
        m.basis.push_back(modes.basisAt(h, uv.x(), uv.y()));
    }
    return m;
}

Similarity knownSimilarity() {
    Similarity t;
    t.rotation = Eigen::AngleAxisd(0.2, Vec3(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
    t.scale = Vec3::Constant(1.07);
    t.translation = Vec3(4.0, -12.0, 30.0);
    return t;
}

Eigen::VectorXd randomWeights(int K, std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::VectorXd w(K);
    for (int k = 0; k < K; ++k) w[k] = n(rng);
    return w;
}

}  // namespace

TEST_CASE("a model head is the template plus the modes' basis times the weights, at every level", "[modes]") {
    const spline::HierarchicalSurface h = threeLevelHead();
    const HeadModes modes = randomModes(h, 6, 1);
    std::mt19937 rng(2);
    const Eigen::VectorXd w = randomWeights(6, rng);
    const spline::HierarchicalSurface m = modelHead(h, modes, w);
    double worst = 0.0, moved = 0.0;
    for (double u = 0.02; u < 1.0; u += 0.07)
        for (double v = 0.03; v < 0.99; v += 0.06) {
            const Vec3 predicted = h.evaluate(u, v).position + modes.basisAt(h, u, v) * w;
            worst = std::max(worst, (m.evaluate(u, v).position - predicted).norm());
            moved = std::max(moved, (m.evaluate(u, v).position - h.evaluate(u, v).position).norm());
        }
    CHECK(moved > 1.0);
    CHECK(worst < 1e-9);
    // No weights: the template itself; too many: an error.
    CHECK((modelHead(h, modes, Eigen::VectorXd()).evaluate(0.4, 0.5).position - h.evaluate(0.4, 0.5).position).norm() ==
          0.0);
    CHECK_THROWS_AS(modelHead(h, modes, Eigen::VectorXd::Zero(7)), Error);
}

TEST_CASE("the statistical fit recovers a model head's weights and similarity from its points", "[modes]") {
    const spline::HierarchicalSurface h = threeLevelHead();
    const int K = 12;
    const HeadModes modes = randomModes(h, K, 3);
    std::mt19937 rng(4);
    const Eigen::VectorXd w = randomWeights(K, rng);
    const Similarity truth = knownSimilarity();
    const std::vector<Vec2> uvs = facePoints();
    spline::HierarchicalSurface head = modelHead(h, modes, w);
    head.transform(truth.linear(), truth.translation, truth.scale.x());
    std::vector<Vec3> tips;
    for (const Vec2& uv : uvs) tips.push_back(head.evaluate(uv.x(), uv.y()).position);
    const double sigma = 0.01;  // noise-free points, held tightly
    Similarity start;           // the identity: 0.2 rad and 30 mm away
    const StatisticalFit fit =
        fitStatistical(modelAt(h, modes, uvs), tips, isotropicNoise(std::vector<double>(tips.size(), sigma)), start);
    REQUIRE(fit.converged);
    // Without noise the estimate's only error is the prior's pull, -lambda C w at the true similarity: with
    // sigma = 0.01 mm that is about 1e-6 per weight (bounded here by twice |C w| plus 1e-5: the similarity
    // moves with the weights, a second-order share).
    const Eigen::VectorXd bias = fit.weightCovariance() * w;
    for (int k = 0; k < K; ++k) CHECK(std::abs(fit.weights[k] - w[k]) <= 2.0 * std::abs(bias[k]) + 1e-5);
    CHECK((fit.transform.rotation - truth.rotation).norm() < 1e-6);
    CHECK(std::abs(fit.transform.scale.x() - truth.scale.x()) < 1e-7);
    CHECK((fit.transform.translation - truth.translation).norm() < 1e-4);
    spline::HierarchicalSurface found = modelHead(h, modes, fit.weights);
    found.transform(fit.transform.linear(), fit.transform.translation, fit.transform.scale.x());
    const mesh::TriangleMesh a = spline::tessellate(found, {64, 64, false});
    const mesh::TriangleMesh b = spline::tessellate(head, {64, 64, false});
    double worst = 0.0;
    for (std::size_t i = 0; i < a.vertexCount(); ++i) worst = std::max(worst, (a.positions[i] - b.positions[i]).norm());
    CHECK(worst < 0.1);
    CHECK(fit.rmsMm < 0.01);
}

TEST_CASE("with noisy tips the posterior SD brackets the face's error as a Gaussian's does", "[modes]") {
    // Heads drawn from the prior, tips with N(0, sigma²) noise per axis: for a linear Gaussian model the
    // posterior is exact, so the error along the normal at any point is within 1 (2) predicted SDs with
    // probability 68.3 % (95.4 %). The similarity is estimated too and is in the (linearised) posterior.
    const spline::HierarchicalSurface h = threeLevelHead();
    const int K = 10;
    const HeadModes modes = randomModes(h, K, 5);
    const std::vector<Vec2> uvs = facePoints();
    const ModelPoints model = modelAt(h, modes, uvs);
    std::vector<Vec2> probes;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 5; ++j) probes.emplace_back(0.32 + 0.36 * i / 9.0, 0.33 + 0.45 * j / 4.0);
    std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> probeBasis;
    for (const Vec2& p : probes) probeBasis.push_back(modes.basisAt(h, p.x(), p.y()));
    std::mt19937 rng(6);
    std::normal_distribution<double> noise(0.0, 1.0);
    const double sigma = 1.5;
    const Similarity truth = knownSimilarity();
    int within1 = 0, within2 = 0, total = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::VectorXd w = randomWeights(K, rng);
        spline::HierarchicalSurface head = modelHead(h, modes, w);
        head.transform(truth.linear(), truth.translation, truth.scale.x());
        std::vector<Vec3> tips;
        for (const Vec2& uv : uvs)
            tips.push_back(head.evaluate(uv.x(), uv.y()).position +
                           sigma * Vec3(noise(rng), noise(rng), noise(rng)));
        const StatisticalFit fit = fitStatistical(model, tips, isotropicNoise(std::vector<double>(tips.size(), sigma)), truth);
        for (std::size_t p = 0; p < probes.size(); ++p) {
            const spline::SurfacePoint t = head.evaluate(probes[p].x(), probes[p].y());
            const Vec3 local = h.evaluate(probes[p].x(), probes[p].y()).position + probeBasis[p] * fit.weights;
            const double e = t.normal.dot(fit.transform.apply(local) - t.position);
            const double sd = fit.normalSd(probeBasis[p], local, t.normal);
            within1 += std::abs(e) <= sd;
            within2 += std::abs(e) <= 2.0 * sd;
            ++total;
        }
    }
    const double share1 = double(within1) / total, share2 = double(within2) / total;
    INFO("within 1 SD " << share1 << ", within 2 SD " << share2);
    CHECK(share1 == Approx(0.683).margin(0.04));
    CHECK(share2 == Approx(0.954).margin(0.02));
}

TEST_CASE("the statistical fit refuses mismatched or meaningless input", "[modes]") {
    const spline::HierarchicalSurface h = threeLevelHead();
    const HeadModes modes = randomModes(h, 3, 7);
    const std::vector<Vec2> uvs = facePoints();
    const ModelPoints model = modelAt(h, modes, uvs);
    std::vector<Vec3> tips = model.mean;
    CHECK_THROWS_AS(fitStatistical(model, tips, isotropicNoise(std::vector<double>(tips.size() - 1, 1.0)), Similarity()), Error);
    std::vector<double> sigmas(tips.size(), 1.0);
    sigmas[4] = 0.0;
    CHECK_THROWS_WITH(fitStatistical(model, tips, isotropicNoise(sigmas), Similarity()), Catch::Contains("tip 4"));
    // Modes made for another surface are refused by name.
    spline::HierarchicalSurface other = likeness::testing::analyticHead();
    CHECK_THROWS_WITH(modelHead(other, modes, Eigen::VectorXd::Zero(3)), Catch::Contains("unknowns"));
}

TEST_CASE("mode files round-trip and a short file is refused with its size", "[modes]") {
    const spline::HierarchicalSurface h = threeLevelHead();
    const HeadModes modes = randomModes(h, 4, 8);
    const std::string path = (std::filesystem::temp_directory_path() / "likeness-modes-test.f32").string();
    writeModes(path, modes);
    const HeadModes back = readModes(path, modes.dofs(), 4);
    CHECK((back.basis() - modes.basis()).cwiseAbs().maxCoeff() < 1e-5);
    CHECK_THROWS_WITH(readModes(path, modes.dofs(), 5), Catch::Contains("bytes, expected"));
    std::filesystem::remove(path);
}

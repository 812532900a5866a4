// Alignment maths: Umeyama recovers a known similarity; the anisotropic fit recovers per-axis scale.
#include <random>

#include <catch2/catch.hpp>

#include "core/similarity_fit.h"

using namespace likeness;

namespace {

std::vector<Vec3> randomPoints(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-80.0, 80.0);
    std::vector<Vec3> p;
    for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
    return p;
}

Similarity knownTransform(Vec3 scale) {
    Similarity T;
    T.rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    T.scale = scale;
    T.translation = Vec3(12.5, -40.0, 7.25);
    return T;
}

}  // namespace

TEST_CASE("fitSimilarity recovers a known isotropic similarity exactly", "[alignment]") {
    const Similarity truth = knownTransform(Vec3::Constant(1.13));
    const std::vector<Vec3> x = randomPoints(12, 3);
    std::vector<Vec3> y;
    for (const Vec3& p : x) y.push_back(truth.apply(p));
    const Similarity fit = fitSimilarity(x, y, {});
    CHECK((fit.rotation - truth.rotation).norm() < 1e-12);
    CHECK((fit.scale - truth.scale).norm() < 1e-12);
    CHECK((fit.translation - truth.translation).norm() < 1e-9);
    CHECK(fit.rotation.determinant() == Approx(1.0));
}

TEST_CASE("fitSimilarity with per-axis scale recovers the scales; rigid keeps scale 1", "[alignment]") {
    const Similarity truth = knownTransform(Vec3(0.92, 1.08, 1.15));
    const std::vector<Vec3> x = randomPoints(40, 5);
    std::vector<Vec3> y;
    for (const Vec3& p : x) y.push_back(truth.apply(p));
    SimilarityFitOptions options;
    options.anisotropic = true;
    options.iterations = 200;
    const Similarity fit = fitSimilarity(x, y, {}, options);
    CHECK((fit.scale - truth.scale).norm() < 1e-6);
    CHECK((fit.rotation - truth.rotation).norm() < 1e-6);
    double worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, (fit.apply(x[i]) - y[i]).norm());
    CHECK(worst < 1e-4);

    options.anisotropic = false;
    options.allowScale = false;
    const Similarity rigid = fitSimilarity(x, y, {}, options);
    CHECK(rigid.scale == Vec3::Ones());
    CHECK(rigid.rotation.determinant() == Approx(1.0));
}

TEST_CASE("fitSimilarity weights: a zero-weight outlier does not move the fit", "[alignment]") {
    const Similarity truth = knownTransform(Vec3::Constant(1.0));
    std::vector<Vec3> x = randomPoints(10, 9), y;
    for (const Vec3& p : x) y.push_back(truth.apply(p));
    x.push_back(Vec3(0, 0, 0));
    y.push_back(Vec3(500, 500, 500));
    std::vector<double> w(x.size(), 1.0);
    w.back() = 0.0;
    const Similarity fit = fitSimilarity(x, y, w);
    CHECK((fit.translation - truth.translation).norm() < 1e-9);
}

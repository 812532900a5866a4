// Anderson acceleration of the last step's passes: exact on a linear fixed-point map, and on the head it
// converges in fewer passes than plain passes, to the same tolerance, positions and tangent planes.
#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Dense>

#include "fit_fixtures.h"
#include "fitting/anderson_acceleration.h"
#include "fitting/surface_fitter.h"
#include "spline/generic_head.h"

using namespace likeness;
using namespace likeness::fitting;

TEST_CASE("Anderson acceleration solves a linear fixed-point map in a few passes", "[fitting][acceleration]") {
    // x <- x + P (b - A x) with A symmetric positive definite, P = 0.9 / its largest eigenvalue
    // (Richardson: slow, its rate is 1 - 0.9 / condition number).
    const int n = 6;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) m(i, j) = u(rng);
    const Eigen::MatrixXd a = m * m.transpose() + 0.05 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = u(rng);
    const double step = 0.9 / Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().maxCoeff();
    const Eigen::VectorXd exact = a.ldlt().solve(b);

    auto run = [&](bool accelerate) {
        AndersonAcceleration anderson(n);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        for (int pass = 1; pass <= 500; ++pass) {
            const Eigen::VectorXd f = step * (b - a * x);
            x += f;
            if (accelerate) x += anderson.step(f);
            if ((x - exact).norm() < 1e-9 * exact.norm()) return pass;
        }
        return 501;
    };
    const int plain = run(false), accelerated = run(true);
    INFO("plain " << plain << " passes, accelerated " << accelerated);
    CHECK(accelerated <= n + 2);  // GMRES-like: at most n + 1 combinations for n unknowns, plus rounding
    CHECK(plain > 5 * accelerated);
}

TEST_CASE("Anderson acceleration takes moves that grow between passes", "[fitting][acceleration]") {
    AndersonAcceleration anderson(3);
    CHECK(anderson.step(Eigen::VectorXd::Constant(2, 1.0)).isZero());  // nothing remembered yet
    const Eigen::VectorXd extra = anderson.step(Eigen::VectorXd::Constant(4, 0.5));
    CHECK(extra.size() == 4);
    CHECK(anderson.remembered() == 1);
    CHECK(extra.allFinite());
    anderson.reset();
    CHECK(anderson.remembered() == 0);
}

TEST_CASE("the accelerated last step converges in fewer passes than plain passes", "[fitting][acceleration]") {
    // 121 points of a smooth relief over a 3-level head, with its normals: plain passes crawl there
    // (the benchmark's 121-constraint, 3-level case).
    spline::HierarchicalSurface s = spline::makeGenericHead();
    const auto relief = [](double u, double v) {
        return 6.0 * std::sin(6.0 * M_PI * u) * std::sin(4.0 * M_PI * v) + 3.0;
    };
    std::vector<Constraint> cs;
    std::mt19937 rng(20240601u);  // the benchmark's points
    std::uniform_real_distribution<double> du(0.0, 1.0), dv(0.15, 0.9);
    for (int k = 0; k < 121; ++k) {
        const double uu = du(rng), vv = dv(rng);
        const auto [p, n] = spline::displacedPoint(s, relief, uu, vv);
        Constraint c;
        c.uv = Vec2(uu, vv);
        c.target = p;
        c.normal = n;
        cs.push_back(c);
    }
    s.refineAll(0);
    s.refineAll(1);
    FitOptions plainOptions;
    plainOptions.accelerationDepth = 0;
    plainOptions.fitTangents = false;
    FitOptions accelerated = plainOptions;
    accelerated.accelerationDepth = 5;
    const FitPlan plan = FitPlan::uniform(3);
    spline::HierarchicalSurface a = s, b = s;
    const FitResult plain = fitSurface(a, cs, plan, plainOptions);
    const FitResult fast = fitSurface(b, cs, plan, accelerated);
    INFO("plain: " << plain.iterations << " iterations, max " << plain.maxResidual << " mm; accelerated: "
                   << fast.iterations << ", " << fast.maxResidual << " mm");
    CHECK(fast.converged);
    CHECK(fast.maxResidual <= 0.01);
    CHECK(fast.iterations * 3 < plain.iterations);

    // With the tangent planes too.
    accelerated.fitTangents = true;
    spline::HierarchicalSurface c = s;
    const FitResult tangents = fitSurface(c, cs, FitPlan{{{0, 0.6}, {1, 0.8}, {2, 1.0}}, {}, {}}, accelerated);
    INFO("with tangent planes: " << tangents.iterations << " iterations, " << tangents.maxResidual << " mm, "
                                 << tangents.maxNormalAngleDeg << " deg");
    CHECK(tangents.converged);
    CHECK(tangents.maxResidual <= 0.01);
    CHECK(tangents.maxNormalAngleDeg <= 0.5);
}

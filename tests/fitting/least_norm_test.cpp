#include <catch2/catch.hpp>

#include "fit_fixtures.h"
#include "fitting/least_norm_solver.h"
#include "fitting/surface_fitter.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::fitting;

TEST_CASE("the least-norm solver meets the rows with the smallest change, in both forms", "[fitting][leastnorm]") {
    // 2 rows, 4 unknowns (row form) and 5 rows, 3 unknowns (normal-equation form).
    LeastNormSolver::Sparse J(2, 4);
    J.insert(0, 0) = 1.0;
    J.insert(0, 1) = 1.0;
    J.insert(1, 2) = 2.0;
    J.insert(1, 3) = 1.0;
    LeastNormSolver s;
    REQUIRE(s.factorize(J, 1e-14));
    CHECK(s.rowForm());
    Eigen::MatrixXd r(2, 1);
    r << 2.0, 5.0;
    const Eigen::MatrixXd x = s.solve(r);
    CHECK(x(0, 0) == Approx(1.0));
    CHECK(x(1, 0) == Approx(1.0));
    CHECK(x(2, 0) == Approx(2.0));
    CHECK(x(3, 0) == Approx(1.0));

    Eigen::MatrixXd dense(5, 3);
    dense << 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1, 1;
    LeastNormSolver::Sparse K = dense.sparseView();
    LeastNormSolver t;
    REQUIRE(t.factorize(K, 1e-14));
    CHECK_FALSE(t.rowForm());
    Eigen::MatrixXd b(5, 1);
    b << 1, 2, 3, 3, 5;  // consistent: x = (1, 2, 3)
    const Eigen::MatrixXd y = t.solve(b);
    CHECK(y(0, 0) == Approx(1.0));
    CHECK(y(1, 0) == Approx(2.0));
    CHECK(y(2, 0) == Approx(3.0));
}

TEST_CASE("the two routes agree where both interpolate exactly", "[fitting][leastnorm]") {
    // Points far apart on a fine level: their supports are disjoint, so equations 6–8 are the
    // least-norm solution too.
    spline::HierarchicalSurface base = likeness::testing::detailedHead();
    std::vector<Constraint> cs;
    for (double u : {0.1, 0.3, 0.5, 0.7, 0.9})
        for (double v : {0.3, 0.5, 0.7}) cs.push_back(likeness::testing::raised(base, u, v, 4.0));
    FitOptions scattered, exact;
    scattered.tolerance = exact.tolerance = 1e-9;
    exact.route = FitRoute::LeastNorm;
    exact.damping = 1e-14;
    spline::HierarchicalSurface a = base, b = base;
    const FitPlan p{{{2, 1.0}}, {}, {}};
    const FitResult ra = fitSurface(a, cs, p, scattered);
    const FitResult rb = fitSurface(b, cs, p, exact);
    CHECK(ra.maxResidual <= 1e-9);
    CHECK(rb.maxResidual <= 1e-9);
    double worst = 0.0;
    for (double u = 0.0; u < 1.0; u += 0.013)
        for (double v = 0.0; v <= 1.0; v += 0.017)
            worst = std::max(worst, (a.evaluate(u, v).position - b.evaluate(u, v).position).norm());
    CHECK(worst <= 1e-8);
}

TEST_CASE("the least-norm route fits positions and tangent planes", "[fitting][leastnorm][tangent]") {
    spline::HierarchicalSurface s = spline::makeGenericHead();
    s.refineAll(0);
    s.refineAll(1);
    std::vector<Constraint> cs;
    for (double u : {0.4, 0.5, 0.6})
        for (double v : {0.45, 0.6, 0.75}) cs.push_back(likeness::testing::raised(s, u, v, 6.0, 15.0));
    FitOptions o;
    o.route = FitRoute::LeastNorm;
    const FitResult r = fitSurface(s, cs, FitPlan{{{0, 0.7}, {1, 0.8}, {2, 1.0}}, {}, {}}, o);
    CHECK(r.converged);
    CHECK(r.maxResidual <= 0.01);
    CHECK(r.maxNormalAngleDeg <= 0.5);
}

#include <catch2/catch.hpp>

#include "fit_fixtures.h"
#include "fitting/surface_fitter.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::fitting;

TEST_CASE("one point with DF = 1 at one level is reached in one step (equation 6)", "[fitting][scattered]") {
    // Finer levels carry no offsets here: with detail present, a coarse step moves the detail's
    // frames and the point moves on (that is the point of the hierarchy), see the next case.
    for (int level = 0; level < 3; ++level) {
        spline::HierarchicalSurface s = spline::makeGenericHead();
        s.refineAll(0);
        s.refineAll(1);
        const Constraint c = likeness::testing::raised(s, 0.47, 0.61, 7.5);
        FitOptions o;
        o.maxIterations = 1;
        o.tolerance = 1e-9;
        const FitResult r = fitSurface(s, {c}, FitPlan{{{level, 1.0}}, {}, {}}, o);
        CHECK(r.iterations == 1);
        CHECK(r.maxResidual <= 1e-9);
        CHECK(r.converged);
    }
}

TEST_CASE("with detail on finer levels, one point is still reached in one step at the finest level", "[fitting][scattered]") {
    spline::HierarchicalSurface s = likeness::testing::detailedHead();
    const Constraint c = likeness::testing::raised(s, 0.47, 0.61, 7.5);
    FitOptions o;
    o.maxIterations = 1;
    const FitResult r = fitSurface(s, {c}, FitPlan{{{2, 1.0}}, {}, {}}, o);
    CHECK(r.maxResidual <= 1e-9);
}

TEST_CASE("the crown unknowns fit like any other (a point on the cap, level 0)", "[fitting][scattered][crown]") {
    spline::HierarchicalSurface s = spline::makeGenericHead();
    const Constraint c = likeness::testing::raised(s, 0.2, 0.97, 4.0);
    FitOptions o;
    o.maxIterations = 1;
    const FitResult r = fitSurface(s, {c}, FitPlan{{{0, 1.0}}, {}, {}}, o);
    CHECK(r.maxResidual <= 1e-9);
    const Vec3 pole = s.evaluate(0.0, 1.0).position;
    for (double u = 0.0; u < 1.0; u += 0.1) CHECK((s.evaluate(u, 1.0).position - pole).norm() <= 1e-9);
}

TEST_CASE("two close points reach 0.01 mm through the levels", "[fitting][scattered]") {
    spline::HierarchicalSurface s = spline::makeGenericHead();
    s.refineAll(0);
    s.refineAll(1);
    s.refineAll(2);
    const std::vector<Constraint> cs = {likeness::testing::raised(s, 0.50, 0.60, 8.0),
                                        likeness::testing::raised(s, 0.505, 0.605, 2.0)};
    const FitResult r = fitSurface(s, cs, FitPlan::uniform(4, 1.0));
    CHECK(r.converged);
    CHECK(r.maxResidual <= 0.01);
    for (const auto& res : r.residuals) CHECK(res.distance <= 0.01);
}

TEST_CASE("DF = 0.4 changes the surface away from the data less than DF = 1.0 (seed 002, Figure 3)", "[fitting][scattered]") {
    // A B-spline patch, two data points, three levels; the surface change is measured at samples
    // farther than 15 mm from both points.
    spline::HierarchicalSurface base{likeness::testing::openPatch(4)};
    base.refineAll(0);
    base.refineAll(1);
    std::vector<Constraint> cs = {likeness::testing::raised(base, 0.40, 0.50, 10.0),
                                  likeness::testing::raised(base, 0.62, 0.50, 10.0)};
    auto change = [&](double df) {
        spline::HierarchicalSurface s = base;
        FitPlan p{{{0, df}, {1, df}, {2, 1.0}}, {}, {}};
        const FitResult r = fitSurface(s, cs, p);
        REQUIRE(r.converged);
        double sum = 0.0;
        int n = 0;
        for (double u = 0.0; u <= 1.0; u += 0.02)
            for (double v = 0.0; v <= 1.0; v += 0.02) {
                const Vec3 p0 = base.evaluate(u, v).position;
                if ((p0 - cs[0].target).norm() < 25.0 || (p0 - cs[1].target).norm() < 25.0) continue;
                sum += (s.evaluate(u, v).position - p0).norm();
                ++n;
            }
        return sum / n;
    };
    const double full = change(1.0), partial = change(0.4);
    INFO("mean change away from the points: DF 1.0 " << full << " mm, DF 0.4 " << partial << " mm");
    CHECK(full > 0.1);
    CHECK(partial < 0.6 * full);
}

TEST_CASE("tangent planes are fitted within 0.5 degrees, interleaved with positions", "[fitting][scattered][tangent]") {
    spline::HierarchicalSurface s = spline::makeGenericHead();
    s.refineAll(0);
    s.refineAll(1);
    std::vector<Constraint> cs;
    for (double u : {0.42, 0.5, 0.58})
        for (double v : {0.45, 0.6, 0.75}) cs.push_back(likeness::testing::raised(s, u, v, 6.0, 15.0));
    const FitResult r = fitSurface(s, cs, FitPlan{{{0, 0.7}, {1, 0.8}, {2, 1.0}}, {}, {}});
    CHECK(r.converged);
    CHECK(r.maxResidual <= 0.01);
    CHECK(r.maxNormalAngleDeg <= 0.5);
    for (const auto& res : r.residuals) CHECK(res.normalAngleDeg <= 0.5);
}

TEST_CASE("data sets fit only at their bound levels", "[fitting][plan]") {
    spline::HierarchicalSurface s = spline::makeGenericHead();
    s.refineAll(0);
    // Data set 1 bound to level 0 only: the level-1 step does not count it.
    std::vector<Constraint> cs = {likeness::testing::raised(s, 0.5, 0.6, 5.0, -1.0, 0),
                                  likeness::testing::raised(s, 0.3, 0.5, 5.0, -1.0, 1)};
    FitPlan p{{{0, 0.5}, {1, 1.0}}, {{1, {0}}}, {}};
    spline::HierarchicalSurface t = s;
    const FitResult r = fitSurface(t, cs, p);
    REQUIRE(r.steps.size() == 2);
    CHECK(r.steps[0].constraints == 2);
    CHECK(r.steps[1].constraints == 2);  // data set 1 iterates at level 0 within the last step
    CHECK(r.converged);
    CHECK(r.maxResidual <= 0.01);
}

TEST_CASE("not converging is a result, not an exception", "[fitting][plan]") {
    spline::HierarchicalSurface s = spline::makeGenericHead();
    Constraint a = likeness::testing::raised(s, 0.5, 0.6, 5.0), b = a;
    b.target += Vec3(0, 0, 3);  // same (u,v), another target
    FitOptions o;
    o.maxIterations = 20;
    FitResult r;
    REQUIRE_NOTHROW(r = fitSurface(s, {a, b}, FitPlan::uniform(1), o));
    CHECK_FALSE(r.converged);
    CHECK(r.maxResidual == Approx(1.5).margin(0.01));  // the two are met halfway
}

TEST_CASE("bad plans and constraints are reported", "[fitting][plan]") {
    spline::HierarchicalSurface s = spline::makeGenericHead();
    const Constraint c = likeness::testing::raised(s, 0.5, 0.6, 5.0);
    CHECK_THROWS_WITH(fitSurface(s, {c}, FitPlan::uniform(2)), Catch::Contains("level 1"));
    CHECK_THROWS_WITH(fitSurface(s, {c}, FitPlan{{{0, 1.5}}, {}, {}}), Catch::Contains("displacement fraction"));
    Constraint bad = c;
    bad.uv.y() = 1.5;
    CHECK_THROWS_WITH(fitSurface(s, {bad}, FitPlan::uniform(1)), Catch::Contains("outside [0, 1]"));
    bad = c;
    bad.weight = 0.0;
    CHECK_THROWS_WITH(fitSurface(s, {bad}, FitPlan::uniform(1)), Catch::Contains("weight"));
}

#include <catch2/catch.hpp>

#include "fit_fixtures.h"
#include "fitting/surface_fitter.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::fitting;

TEST_CASE("a refit after only the targets change equals a fresh fit", "[fitting][fitter]") {
    spline::HierarchicalSurface base = likeness::testing::detailedHead();
    std::vector<Constraint> cs;
    for (double u : {0.38, 0.46, 0.54, 0.62})
        for (double v : {0.42, 0.55, 0.68, 0.8}) cs.push_back(likeness::testing::raised(base, u, v, 5.0, 5.0));
    const FitPlan plan{{{0, 0.6}, {1, 0.8}, {2, 1.0}}, {}, {}};
    for (FitRoute route : {FitRoute::Scattered, FitRoute::LeastNorm}) {
        FitOptions o;
        o.route = route;
        SurfaceFitter fitter(base, cs, plan, o);
        const FitResult first = fitter.fit();
        CHECK(first.converged);
        // A new depth set: every target 3 mm further out along its normal.
        std::vector<Constraint> moved = cs;
        std::vector<Vec3> targets;
        for (Constraint& c : moved) {
            c.target += 3.0 * *c.normal;
            targets.push_back(c.target);
        }
        fitter.setTargets(targets);
        const FitResult refit = fitter.fit();
        spline::HierarchicalSurface fresh = base;
        const FitResult direct = fitSurface(fresh, moved, plan, o);
        CHECK(refit.converged);
        CHECK(refit.maxResidual == Approx(direct.maxResidual).margin(1e-12));
        CHECK(fitter.surface().flattened().controlPoints() == fresh.flattened().controlPoints());
        // The refit starts from the template, not from the previous fit.
        CHECK(fitter.base().flattened().controlPoints() == base.flattened().controlPoints());
    }
}

TEST_CASE("the report lists every step and the totals", "[fitting][fitter]") {
    spline::HierarchicalSurface base = spline::makeGenericHead();
    base.refineAll(0);
    const std::vector<Constraint> cs = {likeness::testing::raised(base, 0.5, 0.6, 5.0)};
    const FitResult r = fitSurface(base, cs, FitPlan{{{0, 0.5}, {1, 1.0}}, {}, {}});
    const std::string text = formatFitReport(r);
    CHECK(text.find("level") != std::string::npos);
    CHECK(text.find("converged") != std::string::npos);
    CHECK(r.steps.size() == 2);
    CHECK(r.steps[0].maxAfter == Approx(2.5).margin(0.01));  // DF 0.5 of 5 mm
}

// Sculpt edits on a surface: soft-selection weights, edits added to fitted offsets, detail riding along when
// a coarser level moves (seed 002, Fig. 8), refinements making new levels, and errors for edits that do not fit.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "document/sculpt.h"
#include "spline/generic_head.h"

using namespace likeness;
using namespace likeness::document;
using namespace likeness::project;

namespace {

spline::HierarchicalSurface twoLevelHead() {
    spline::HierarchicalSurface h = spline::makeGenericHead();
    h.refineAll(0);
    return h;
}

}  // namespace

TEST_CASE("A soft selection weighs points by their distance to the centre", "[studio][sculpt]") {
    const spline::HierarchicalSurface h = twoLevelHead();
    const SoftSelection one = softSelection(h, 1, {16, 14}, 0);
    REQUIRE(one.points.size() == 1);
    CHECK(one.weights[0] == 1.0);

    const double radius = 40.0;
    const SoftSelection s = softSelection(h, 1, {16 + 32, 14}, radius);  // u wraps to 16
    REQUIRE(s.points.size() > 4);
    CHECK(s.points[0] == ControlIndex{16, 14});
    const Vec3 c = h.controlPoint(1, 16, 14);
    for (std::size_t k = 1; k < s.points.size(); ++k) {
        const double d = (h.controlPoint(1, s.points[k][0], s.points[k][1]) - c).norm();
        CHECK(d < radius);
        const double t = 1 - (d / radius) * (d / radius);
        CHECK(s.weights[k] == Approx(t * t));
        CHECK(s.weights[k] < 1.0);
    }
    CHECK_THROWS_AS(softSelection(h, 2, {0, 0}, 5), Error);
    // Level 0's pole is one point, whatever column names it.
    const int top = h.domain(0).cellsV;
    CHECK(canonicalControlIndex(h, 0, {5, top}) == ControlIndex{0, top});
}

TEST_CASE("Sculpt offsets add to the fitted ones and ride along when a coarser level moves", "[studio][sculpt]") {
    spline::HierarchicalSurface fitted = twoLevelHead();
    fitted.setOffset(1, 16, 14, Vec3(0.5, 0, 2));  // as a fit might leave it
    SculptEdits edits;
    edits.offsets[1][{16, 14}] = Vec3(0, 0, 3);

    spline::HierarchicalSurface a = fitted;
    applySculpt(a, edits);
    CHECK((a.offset(1, 16, 14) - Vec3(0.5, 0, 5)).norm() < 1e-12);
    CHECK((a.controlPoint(1, 16, 14) - fitted.controlPoint(1, 16, 14) - 3.0 * fitted.frame(1, 16, 14).col(2)).norm() <
          1e-9);

    // A level-0 edit turns the region: the level-1 edit keeps its local offset, so its world displacement
    // follows the new normal.
    edits.offsets[0][{8, 6}] = Vec3(0, 0, 25);
    spline::HierarchicalSurface b = fitted;
    applySculpt(b, edits);
    CHECK((b.offset(1, 16, 14) - Vec3(0.5, 0, 5)).norm() < 1e-12);
    CHECK((b.frame(1, 16, 14).col(2) - fitted.frame(1, 16, 14).col(2)).norm() > 0.01);
    spline::HierarchicalSurface coarseOnly = fitted;
    SculptEdits level0;
    level0.offsets[0] = edits.offsets[0];
    applySculpt(coarseOnly, level0);
    CHECK((b.controlPoint(1, 16, 14) - coarseOnly.controlPoint(1, 16, 14) - 3.0 * b.frame(1, 16, 14).col(2)).norm() <
          1e-9);
}

TEST_CASE("Refinements add levels before offsets apply; edits that do not fit throw", "[studio][sculpt]") {
    const spline::HierarchicalSurface fitted = twoLevelHead();
    SculptEdits edits;
    for (int cu = 12; cu < 20; ++cu)
        for (int cv = 10; cv < 18; ++cv) edits.refined[1].insert({cu, cv});
    spline::HierarchicalSurface s = fitted;
    applySculpt(s, edits);
    REQUIRE(s.levelCount() == 3);
    const auto active = s.activeControlPoints(2);
    REQUIRE_FALSE(active.empty());
    const Vec3 before = s.controlPoint(2, active[0][0], active[0][1]);
    CHECK((before - fitted.evaluate(0.5, 0.6).position).norm() > 0);  // just a point on the surface
    edits.offsets[2][active[0]] = Vec3(0, 0, 1);
    spline::HierarchicalSurface t = fitted;
    applySculpt(t, edits);
    CHECK((t.controlPoint(2, active[0][0], active[0][1]) - before).norm() == Approx(1.0));

    SculptEdits missingLevel;
    missingLevel.offsets[4][{0, 0}] = Vec3(1, 0, 0);
    spline::HierarchicalSurface u = fitted;
    CHECK_THROWS_WITH(applySculpt(u, missingLevel), Catch::Contains("level 4 does not exist"));
    SculptEdits outside;
    outside.offsets[2][{0, 0}] = Vec3(1, 0, 0);
    outside.refined = edits.refined;
    spline::HierarchicalSurface w = fitted;
    CHECK_THROWS_AS(applySculpt(w, outside), Error);
}

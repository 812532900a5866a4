#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "spline/hierarchical_surface.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::spline;

namespace {

double maxDifference(const HierarchicalSurface& a, const HierarchicalSurface& b) {
    double m = 0.0;
    for (double u = 0.0; u < 1.0; u += 0.031)
        for (double v = 0.0; v <= 1.0; v += 0.029) m = std::max(m, (a.evaluate(u, v).position - b.evaluate(u, v).position).norm());
    return m;
}

RigidTransform someMotion() {
    RigidTransform t;
    t.rotation = Eigen::AngleAxisd(0.7, Vec3(0.3, 1.0, -0.2).normalized()).toRotationMatrix();
    t.translation = Vec3(12.0, -40.0, 7.5);
    return t;
}

}  // namespace

TEST_CASE("refining with zero offsets leaves the surface unchanged", "[spline][hierarchy]") {
    const HierarchicalSurface base = makeGenericHead();
    HierarchicalSurface refined = base;
    refined.refineAll(0);
    refined.refine(1, {{10, 10}, {11, 10}, {12, 10}, {11, 11}, {11, 12}});
    refined.refineAll(2);
    CHECK(refined.levelCount() == 4);
    CHECK(maxDifference(base, refined) <= 1e-12);
}

TEST_CASE("hierarchical evaluation (sum of level contributions) equals the flattened tensor surface", "[spline][hierarchy]") {
    HierarchicalSurface h = likeness::testing::detailedHead();
    h.refine(2, {{40, 30}, {41, 30}, {42, 30}, {40, 31}, {41, 31}, {42, 31}, {41, 32}});
    h.setOffsets(3, h.activeControlPoints(3), std::vector<Vec3>(h.activeControlPoints(3).size(), Vec3(0.3, -0.2, 2.0)));
    REQUIRE(h.levelCount() == 4);
    std::vector<TensorSurface> levels;
    for (int l = 0; l < h.levelCount(); ++l) levels.push_back(h.levelContribution(l));
    double worst = 0.0;
    for (double u = 0.0; u < 1.0; u += 0.0173)
        for (double v = 0.0; v <= 1.0; v += 0.0191) {
            Vec3 sum = Vec3::Zero();
            for (const TensorSurface& t : levels) sum += t.evaluatePosition(u, v);
            worst = std::max(worst, (sum - h.evaluate(u, v).position).norm());
        }
    CHECK(worst <= 1e-10);
}

TEST_CASE("a bump at level 2 moves rigidly with level 0", "[spline][hierarchy]") {
    HierarchicalSurface h = makeGenericHead();
    h.refineAll(0);
    h.refineAll(1);
    // A nose-like bump: level-2 points around the front pushed out along their normals.
    std::vector<std::array<int, 2>> pts;
    std::vector<Vec3> offs;
    for (const auto& [i, j] : h.activeControlPoints(2)) {
        const auto [u, v] = h.domain(2).greville(i, j);
        const double r2 = std::pow((u - 0.5) / 0.03, 2) + std::pow((v - 0.6) / 0.05, 2);
        if (r2 < 4.0) {
            pts.push_back({i, j});
            offs.emplace_back(0.0, 0.0, 12.0 * std::exp(-r2));
        }
    }
    REQUIRE(pts.size() > 5);
    h.setOffsets(2, pts, offs);
    HierarchicalSurface moved = h;
    const RigidTransform t = someMotion();
    moved.transform(t);
    double worst = 0.0;
    for (double u = 0.0; u < 1.0; u += 0.0137)
        for (double v = 0.0; v <= 1.0; v += 0.0171)
            worst = std::max(worst, (moved.evaluate(u, v).position - t.apply(h.evaluate(u, v).position)).norm());
    CHECK(worst <= 1e-6);
    // Offsets are unchanged: the shape relative to the surface is preserved exactly.
    for (std::size_t k = 0; k < pts.size(); ++k) CHECK(moved.offset(2, pts[k][0], pts[k][1]) == offs[k]);
}

TEST_CASE("detail rides along when a coarse control point is edited", "[spline][hierarchy]") {
    HierarchicalSurface h = likeness::testing::detailedHead();
    const Vec3 before = h.offset(2, 32, 28);
    const Vec3 p0 = h.controlPoint(2, 32, 28);
    h.moveControlPoint(0, 8, 7, Vec3(0, 0, 10));
    CHECK(h.offset(2, 32, 28) == before);
    CHECK((h.controlPoint(2, 32, 28) - p0).norm() > 0.1);  // carried along with the coarse edit
    // The level-2 control point is still its refined parent plus R * offset.
    const Mat3 R = h.frame(2, 32, 28);
    const Vec3 parentPart = h.cumulative(1).subdivided().controlPoint(32, 28);
    CHECK((parentPart + R * before - h.controlPoint(2, 32, 28)).norm() <= 1e-9);
    CHECK((R.transpose() * R - Mat3::Identity()).norm() <= 1e-12);
}

TEST_CASE("the crown stays closed under editing and fitting unknowns", "[spline][hierarchy][crown]") {
    HierarchicalSurface h = likeness::testing::detailedHead();
    h.moveControlPoint(0, 3, h.domain(0).cellsV - 1, Vec3(4, 2, -3));  // a ring point
    h.moveControlPoint(0, 0, h.domain(0).cellsV, Vec3(0, 5, 1));        // the pole
    const Vec3 pole = h.evaluate(0.0, 1.0).position;
    for (double u = 0.0; u < 1.0; u += 0.05) CHECK((h.evaluate(u, 1.0).position - pole).norm() <= 1e-9);
    CHECK_FALSE(h.isActive(2, 5, h.domain(2).cellsV));      // locked pole row
    CHECK_FALSE(h.isActive(2, 5, h.domain(2).cellsV - 1));  // locked ring row
    CHECK(h.isActive(2, 5, h.domain(2).cellsV - 2));
    CHECK_THROWS_WITH(h.moveControlPoint(2, 5, h.domain(2).cellsV, Vec3(1, 0, 0)), Catch::Contains("not editable"));
}

TEST_CASE("moving many control points at once equals moving them one by one", "[spline][hierarchy]") {
    const HierarchicalSurface h = likeness::testing::detailedHead();
    const int top = h.domain(0).cellsV;
    const std::vector<std::array<int, 2>> level0 = {{8, 7}, {3, top - 1}, {0, top}, {8, 7}};
    const std::vector<Vec3> d0 = {Vec3(0, 0, 4), Vec3(1, 2, -3), Vec3(0, 3, 1), Vec3(1, 0, 0)};
    const std::vector<std::array<int, 2>> level2 = {{32, 28}, {33, 28}};
    const std::vector<Vec3> d2 = {Vec3(0.5, 0, 1), Vec3(0, -0.5, 2)};
    HierarchicalSurface batch = h, single = h;
    batch.moveControlPoints(0, level0, d0);
    batch.moveControlPoints(2, level2, d2);
    for (std::size_t k = 0; k < level0.size(); ++k) single.moveControlPoint(0, level0[k][0], level0[k][1], d0[k]);
    for (std::size_t k = 0; k < level2.size(); ++k) single.moveControlPoint(2, level2[k][0], level2[k][1], d2[k]);
    double worst = 0;
    for (double u = 0.0; u < 1.0; u += 0.05)
        for (double v = 0.0; v <= 1.0; v += 0.05)
            worst = std::max(worst, (batch.evaluate(u, v).position - single.evaluate(u, v).position).norm());
    CHECK(worst <= 1e-9);
    // A point that cannot move stops the whole batch before anything moves.
    HierarchicalSurface refused = h;
    CHECK_THROWS_WITH(refused.moveControlPoints(2, {{32, 28}, {5, h.domain(2).cellsV}}, {Vec3(1, 0, 0), Vec3(1, 0, 0)}),
                      Catch::Contains("not editable"));
    CHECK(refused.controlPoint(2, 32, 28) == h.controlPoint(2, 32, 28));
}

TEST_CASE("the crown normal is continuous", "[spline][hierarchy][crown]") {
    const HierarchicalSurface h = likeness::testing::detailedHead();
    const SurfacePoint pole = h.evaluate(0.3, 1.0);
    REQUIRE(pole.normal.norm() == Approx(1.0));
    CHECK(pole.normal.y() > 0.9);  // the top of the head faces up
    for (double u = 0.0; u < 1.0; u += 0.01) {
        CHECK((h.evaluate(u, 1.0).normal - pole.normal).norm() <= 1e-9);  // one normal at the pole
        const double angle = std::acos(std::clamp(h.evaluate(u, 1.0 - 1e-5).normal.dot(pole.normal), -1.0, 1.0));
        CHECK(angle * 180.0 / std::numbers::pi <= 0.05);  // nearby normals converge to it
    }
}

TEST_CASE("regions: only control points whose support lies in refined cells are active", "[spline][hierarchy]") {
    HierarchicalSurface h = makeGenericHead();
    h.refine(0, {{7, 5}, {8, 5}, {7, 6}, {8, 6}});  // a 2x2 block of level-0 cells
    // Fine points with support inside [7,9]x[5,7] in coarse units: fine index 2c..2c+... only the centre.
    const auto active = h.activeControlPoints(1);
    REQUIRE(!active.empty());
    for (const auto& [i, j] : active) {
        CHECK(i >= 16);
        CHECK(i <= 16);
        CHECK(j >= 12);
        CHECK(j <= 12);
    }
    CHECK_THROWS_WITH(h.refine(0, {{99, 0}}), Catch::Contains("outside"));
    CHECK_THROWS_WITH(h.refine(3, {{0, 0}}), Catch::Contains("does not exist"));
}

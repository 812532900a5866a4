#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "spline/hierarchical_surface.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::spline;

namespace {

double maxDifference(const HierarchicalSurface& a, const HierarchicalSurface& b) {
    double m = 0.0;
    for (double u = 0.0; u < 1.0; u += 0.031)
        for (double v = 0.0; v <= 1.0; v += 0.029)
            m = std::max(m, (a.evaluate(u, v).position - b.evaluate(u, v).position).norm());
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

TEST_CASE("hierarchical evaluation (sum of level contributions) equals the flattened tensor surface",
          "[spline][hierarchy]") {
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
    h.moveControlPoint(0, 0, h.domain(0).cellsV, Vec3(0, 5, 1));       // the pole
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

namespace {

// Largest difference, over every level, between the cumulative control points and the frames of the
// active points of `h` and those of a copy rebuilt whole.
double differenceToRebuilt(const HierarchicalSurface& h) {
    HierarchicalSurface full = h;
    full.rebuild();
    double worst = 0.0;
    for (int l = 0; l < h.levelCount(); ++l) {
        const auto& a = h.cumulative(l).controlPoints();
        const auto& b = full.cumulative(l).controlPoints();
        for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k] - b[k]).norm());
        if (l == 0) continue;
        for (const auto& [i, j] : h.activeControlPoints(l))
            worst = std::max(worst, (h.frame(l, i, j) - full.frame(l, i, j)).norm());
    }
    return worst;
}

// Random edits, one to three points at a time, on a random level: moving control points (level 0:
// the whole net, crown ring and pole included) and setting offsets, each checked against the full
// rebuild. Returns the largest difference seen.
double randomEdits(HierarchicalSurface& h, int edits, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-3.0, 3.0);
    double worst = 0.0;
    for (int e = 0; e < edits; ++e) {
        const int level = std::uniform_int_distribution<int>(0, h.levelCount() - 1)(rng);
        const int count = std::uniform_int_distribution<int>(1, 3)(rng);
        if (level == 0) {
            const SurfaceDomain& d = h.domain(0);
            const int i0 = d.periodicU ? 0 : -1, i1 = d.periodicU ? d.cellsU - 1 : d.cellsU + 1;
            const int j1 = d.closedCrown ? d.cellsV : d.cellsV + 1;
            for (int c = 0; c < count; ++c) {
                const int i = std::uniform_int_distribution<int>(i0, i1)(rng);
                const int j = std::uniform_int_distribution<int>(-1, j1)(rng);
                h.moveControlPoint(0, i, j, Vec3(U(rng), U(rng), U(rng)));
            }
        } else {
            const auto active = h.activeControlPoints(level);
            std::uniform_int_distribution<std::size_t> pick(0, active.size() - 1);
            std::vector<std::array<int, 2>> pts;
            std::vector<Vec3> offs;
            for (int c = 0; c < count; ++c) {
                pts.push_back(active[pick(rng)]);
                offs.emplace_back(U(rng), U(rng), U(rng));
            }
            if (e % 2)
                h.setOffsets(level, pts, offs);
            else
                for (std::size_t c = 0; c < pts.size(); ++c) h.moveControlPoint(level, pts[c][0], pts[c][1], offs[c]);
        }
        worst = std::max(worst, differenceToRebuilt(h));
    }
    return worst;
}

// The generic head with level 1 everywhere, level 2 over a block across the u seam reaching the
// locked crown rows and a small block beside the neck, level 3 across the seam inside it.
HierarchicalSurface seamAndCrownHead() {
    HierarchicalSurface h = makeGenericHead();
    h.refineAll(0);
    std::vector<std::array<int, 2>> cells;
    for (int cv = 14; cv < 24; ++cv)
        for (int cu : {28, 29, 30, 31, 0, 1, 2, 3}) cells.push_back({cu, cv});
    for (int cv = 0; cv < 3; ++cv)
        for (int cu = 10; cu < 14; ++cu) cells.push_back({cu, cv});
    h.refine(1, cells);
    cells.clear();
    for (int cv = 30; cv < 46; ++cv)
        for (int cu : {60, 61, 62, 63, 0, 1, 2, 3, 4}) cells.push_back({cu, cv});
    h.refine(2, cells);
    return h;
}

}  // namespace

TEST_CASE("local rebuilds equal the full rebuild after random edits on every level", "[spline][hierarchy][rebuild]") {
    SECTION("closed head: periodic u wrap, crown rows, region boundaries") {
        HierarchicalSurface h = seamAndCrownHead();
        REQUIRE(h.levelCount() == 4);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> U(-1.0, 1.0);
        for (int l = 1; l < h.levelCount(); ++l) {
            const auto pts = h.activeControlPoints(l);
            std::vector<Vec3> offs;
            for (std::size_t k = 0; k < pts.size(); ++k) offs.emplace_back(U(rng), U(rng), U(rng));
            h.setOffsets(l, pts, offs);
        }
        CHECK(differenceToRebuilt(h) <= 1e-12);
        CHECK(randomEdits(h, 120, 5) <= 1e-12);
        // Detail rides along: a level-0 edit after all that still leaves every offset as it was.
        const auto [i3, j3] = h.activeControlPoints(3).front();
        const Vec3 before = h.offset(3, i3, j3);
        h.moveControlPoint(0, 0, 9, Vec3(0, 4, 0));
        CHECK(h.offset(3, i3, j3) == before);
        CHECK(differenceToRebuilt(h) <= 1e-12);
    }
    SECTION("open patch: both open ends in u and v") {
        TensorSurface patch = likeness::testing::openPatch(6);
        likeness::testing::jitter(patch, 2.0);
        HierarchicalSurface h(patch);
        h.refineAll(0);
        h.refine(1, {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {9, 10}, {10, 10}, {11, 10}, {10, 11}, {11, 11}});
        REQUIRE(h.levelCount() == 3);
        CHECK(randomEdits(h, 120, 9) <= 1e-12);
    }
}

TEST_CASE("deferred edits read where refreshed equal eager edits; refresh completes them",
          "[spline][hierarchy][rebuild]") {
    HierarchicalSurface eager = seamAndCrownHead();
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> U(-2.0, 2.0), P(0.0, 1.0);
    for (int l = 1; l < eager.levelCount(); ++l) {
        const auto pts = eager.activeControlPoints(l);
        std::vector<Vec3> offs;
        for (std::size_t k = 0; k < pts.size(); ++k) offs.emplace_back(U(rng), U(rng), U(rng));
        eager.setOffsets(l, pts, offs);
    }
    HierarchicalSurface deferred = eager;
    const SurfaceDomain& fd = eager.flattened().domain();
    bool sawStale = false;
    double worstPoint = 0.0, worstPartial = 0.0;
    for (int e = 0; e < 80; ++e) {
        const int level = std::uniform_int_distribution<int>(0, eager.levelCount() - 1)(rng);
        std::uniform_int_distribution<int> pick(0, eager.dofCount(level) - 1);
        std::vector<int> dofs;
        std::vector<Vec3> deltas;
        for (int c = std::uniform_int_distribution<int>(1, 4)(rng); c > 0; --c) {
            dofs.push_back(pick(rng));
            deltas.emplace_back(U(rng), U(rng), U(rng));
        }
        eager.addDisplacements(level, dofs, deltas);
        deferred.addDisplacementsDeferred(level, dofs, deltas);
        sawStale = sawStale || !deferred.upToDate();
        for (int q = 0; q < 5; ++q) {
            const Stencil st = makeStencil(fd, P(rng), P(rng));
            deferred.refreshFinest(std::vector<int>(st.index.begin(), st.index.begin() + st.count));
            const SurfacePoint a = eager.flattened().evaluate(st), b = deferred.evaluateFinest(st);
            worstPoint = std::max(worstPoint, (a.position - b.position).norm());
            worstPartial = std::max({worstPartial, (a.du - b.du).norm(), (a.dv - b.dv).norm()});
        }
    }
    CHECK(sawStale);
    CHECK(worstPoint <= 1e-12);
    CHECK(worstPartial <= 1e-9);
    deferred.refresh();
    REQUIRE(deferred.upToDate());
    double worst = 0.0;
    for (int l = 0; l < eager.levelCount(); ++l) {
        const auto& a = eager.cumulative(l).controlPoints();
        const auto& b = deferred.cumulative(l).controlPoints();
        for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k] - b[k]).norm());
    }
    CHECK(worst <= 1e-12);
    CHECK(differenceToRebuilt(deferred) <= 1e-12);
}

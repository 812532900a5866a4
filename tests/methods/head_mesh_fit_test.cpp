#include <catch2/catch.hpp>

#include "forensic/forensic_fixtures.h"
#include "methods/head_mesh_fit.h"
#include "spline/closest_parameter.h"
#include "spline/tessellate.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;

namespace {

// Options that keep the test quick; the accuracy figures hold at the defaults too.
HeadMeshFitOptions quickOptions() {
    HeadMeshFitOptions o;
    o.samplesU = 256;
    o.samplesV = 192;
    o.meshSampleSpacing = 4.0;
    return o;
}

}  // namespace

TEST_CASE("a fine tessellation of a known head is recovered by the fit", "[forensic][fit]") {
    const spline::HierarchicalSurface truth = likeness::testing::analyticHead();
    const mesh::TriangleMesh m = spline::tessellate(truth, {256, 256, false});
    const HeadMeshFit fit = fitHeadToMesh(m, quickOptions());
    const HeadFitReport& r = fit.report;
    INFO(formatHeadFitReport(r));
    CHECK(r.fitSamples > r.rays / 2);
    CHECK(fit.surface.levelCount() == 4);
    // The tessellation is within ~0.01 mm of the truth (chords of 256 x 256); the fit recovers it.
    CHECK(r.meshToSurface.rms < 0.03);
    CHECK(r.meshToSurfaceFace.rms < 0.03);
    CHECK(r.surfaceToMesh.rms < 0.03);
    CHECK(r.surfaceToMeshFace.rms < 0.03);
    CHECK(r.meshToSurface.max < 0.3);
    CHECK(r.meshToSurfaceFace.samples > 1000);

    // Truth -> fit, on an independent grid of the truth surface away from the neck opening.
    const spline::ClosestParameterFinder finder(fit.surface);
    double sum2 = 0.0, worst = 0.0;
    int n = 0;
    for (int j = 0; j <= 40; ++j)
        for (int i = 0; i < 80; ++i) {
            const double v = 0.05 + 0.95 * j / 40.0;
            const Vec3 p = truth.evaluate((i + 0.5) / 80.0, v).position;
            const double d = finder.find(p).distance;
            sum2 += d * d;
            worst = std::max(worst, d);
            ++n;
        }
    CHECK(std::sqrt(sum2 / n) < 0.03);
    CHECK(worst < 0.3);
}

TEST_CASE("refinement covers the face only, and the coarse fit is worse than the refined one", "[forensic][fit]") {
    const spline::HierarchicalSurface truth = likeness::testing::analyticHead();
    const mesh::TriangleMesh m = spline::tessellate(truth, {256, 256, false});
    HeadMeshFitOptions coarse = quickOptions();
    coarse.uniformLevels = 1;
    coarse.faceLevels = 0;
    coarse.reparameterisations = 1;
    const HeadMeshFit a = fitHeadToMesh(m, coarse);
    const HeadMeshFit b = fitHeadToMesh(m, quickOptions());
    CHECK(a.surface.levelCount() == 2);
    CHECK(b.surface.levelCount() == 4);
    // Levels 1 and 2 cover everything; level 3 only part of the domain, around the front (u = 0.5).
    const spline::SurfaceDomain& d1 = b.surface.domain(1);
    const spline::SurfaceDomain& d2 = b.surface.domain(2);
    CHECK(b.surface.refinedCells(2).size() == static_cast<std::size_t>(d1.cellsU * d1.cellsV));
    const auto cells = b.surface.refinedCells(3);
    CHECK(!cells.empty());
    CHECK(cells.size() < static_cast<std::size_t>(d2.cellsU * d2.cellsV) / 3);
    for (const auto& c : cells) {
        const double u = (c[0] + 0.5) / d2.cellsU;
        CHECK(u > 0.2);
        CHECK(u < 0.8);
    }
    CHECK(b.report.meshToSurfaceFace.rms < a.report.meshToSurfaceFace.rms);
}

TEST_CASE("a mesh that is not in the template frame is rejected", "[forensic][fit]") {
    // A small sphere far from the ray centre: no ray hits it.
    mesh::TriangleMesh m = spline::tessellate(spline::makeGenericHead(), {32, 32, false});
    for (Vec3& p : m.positions) p = 0.01 * p + Vec3(500, 0, 0);
    CHECK_THROWS_WITH(fitHeadToMesh(m, quickOptions()), Catch::Contains("rays hit the mesh"));
}

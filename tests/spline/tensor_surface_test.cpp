#include <catch2/catch.hpp>

#include "spline/tensor_surface.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::spline;

namespace {

void checkDerivatives(const TensorSurface& t, double u, double v) {
    const double h = 1e-6;
    const SurfacePoint sp = t.evaluate(u, v);
    const Vec3 fdU = (t.evaluatePosition(u + h, v) - t.evaluatePosition(u - h, v)) / (2 * h);
    const Vec3 fdV = (t.evaluatePosition(u, v + h) - t.evaluatePosition(u, v - h)) / (2 * h);
    CHECK((sp.du - fdU).norm() <= 1e-6 * sp.du.norm() + 1e-9);
    CHECK((sp.dv - fdV).norm() <= 1e-6 * sp.dv.norm() + 1e-9);
}

}  // namespace

TEST_CASE("partials of an open patch match central differences (relative 1e-6)", "[spline][tensor]") {
    TensorSurface t = likeness::testing::openPatch(5);
    likeness::testing::jitter(t, 5.0);
    for (double u = 0.05; u < 1.0; u += 0.11)
        for (double v = 0.05; v < 1.0; v += 0.13) checkDerivatives(t, u, v);
}

TEST_CASE("partials of the closed head match central differences, across the u seam too", "[spline][tensor]") {
    const HierarchicalSurface head = makeGenericHead();
    TensorSurface t = head.flattened();
    for (double u : {0.0, 1e-3, 0.25, 0.5, 0.77, 0.999})
        for (double v = 0.03; v < 0.97; v += 0.09) checkDerivatives(t, u, v);
}

TEST_CASE("subdivision is exact knot insertion", "[spline][tensor]") {
    TensorSurface open = likeness::testing::openPatch(3);
    likeness::testing::jitter(open, 4.0);
    const TensorSurface openFine = open.subdivided();
    const HierarchicalSurface head = makeGenericHead();
    const TensorSurface& closed = head.flattened();
    const TensorSurface closedFine = closed.subdivided().subdivided();
    for (double u = 0.0; u <= 1.0; u += 0.037)
        for (double v = 0.0; v <= 1.0; v += 0.041) {
            CHECK((open.evaluatePosition(u, v) - openFine.evaluatePosition(u, v)).norm() <= 1e-12);
            const SurfacePoint a = closed.evaluate(u, v), b = closedFine.evaluate(u, v);
            CHECK((a.position - b.position).norm() <= 1e-11);
            CHECK((a.du - b.du).norm() <= 1e-9);
        }
}

TEST_CASE("grid evaluation equals point evaluation", "[spline][tensor]") {
    const TensorSurface t = likeness::testing::detailedHead().flattened();
    std::vector<double> us, vs;
    for (int a = 0; a < 17; ++a) us.push_back(a / 17.0);
    for (int b = 0; b <= 13; ++b) vs.push_back(b / 13.0);
    std::vector<SurfacePoint> grid;
    t.evaluateGrid(us, vs, grid);
    for (std::size_t b = 0; b < vs.size(); ++b)
        for (std::size_t a = 0; a < us.size(); ++a) {
            const SurfacePoint p = t.evaluate(us[a], vs[b]);
            const SurfacePoint& g = grid[b * us.size() + a];
            CHECK((p.position - g.position).norm() <= 1e-10);
            CHECK((p.du - g.du).norm() <= 1e-8);
            CHECK((p.dv - g.dv).norm() <= 1e-8);
            CHECK((p.normal - g.normal).norm() <= 1e-9);
        }
}

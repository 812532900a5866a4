#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "spline/closest_parameter.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::spline;

namespace {

// Distance between two parameters, u periodic.
double parameterGap(const Vec2& a, const Vec2& b) {
    double du = std::abs(a.x() - b.x());
    du = std::min(du, 1.0 - du);
    return std::max(du, std::abs(a.y() - b.y()));
}

}  // namespace

TEST_CASE("a point raised along the normal projects back to its own parameter", "[spline][closest]") {
    const HierarchicalSurface head = likeness::testing::detailedHead();
    const ClosestParameterFinder finder(head);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(0.0, 1.0), V(0.05, 0.9), H(-2.0, 2.0);
    for (int k = 0; k < 200; ++k) {
        const Vec2 uv(U(rng), V(rng));
        const SurfacePoint s = head.evaluate(uv.x(), uv.y());
        const double h = H(rng);
        const Vec3 p = s.position + h * s.normal;
        const ClosestParameterResult r = finder.find(p);
        INFO("u " << uv.x() << " v " << uv.y() << " height " << h);
        CHECK(r.converged);
        CHECK(parameterGap(r.uv, uv) < 1e-8);
        CHECK(r.distance == Approx(std::abs(h)).margin(1e-8));
        CHECK((r.point - head.evaluate(r.uv.x(), r.uv.y()).position).norm() < 1e-12);
    }
}

TEST_CASE("the projection is never farther than a dense brute-force search and is a foot point", "[spline][closest]") {
    const HierarchicalSurface head = likeness::testing::detailedHead(5);
    const TensorSurface& t = head.flattened();
    const ClosestParameterFinder finder(head);
    // Brute force: a 600 x 400 grid of the surface.
    const int nu = 600, nv = 400;
    std::vector<double> us, vs;
    for (int i = 0; i < nu; ++i) us.push_back(double(i) / nu);
    for (int j = 0; j <= nv; ++j) vs.push_back(double(j) / nv);
    std::vector<Vec3> grid(us.size() * vs.size());
    t.evaluateGrid(us, vs, grid.data(), nullptr);
    std::mt19937 rng(19);
    std::uniform_real_distribution<double> X(-110.0, 110.0), Y(-160.0, 130.0), Z(-110.0, 110.0);
    for (int k = 0; k < 60; ++k) {
        const Vec3 p(X(rng), Y(rng), Z(rng));
        double brute = std::numeric_limits<double>::infinity();
        for (const Vec3& q : grid) brute = std::min(brute, (q - p).norm());
        const ClosestParameterResult r = finder.find(p);
        INFO("point " << p.transpose());
        CHECK(r.distance <= brute + 1e-9);
        CHECK(r.distance >= brute - 0.5);  // the dense grid is within 0.5 mm of the surface's foot point
        // A foot point inside the domain: the offset is perpendicular to both partials.
        if (r.uv.y() > 1e-6 && r.uv.y() < 1.0 - 1e-6 && r.distance > 1e-6) {
            const SurfacePoint s = head.evaluate(r.uv.x(), r.uv.y());
            const Vec3 dir = (p - s.position) / r.distance;
            CHECK(std::abs(dir.dot(s.du.normalized())) < 1e-7);
            CHECK(std::abs(dir.dot(s.dv.normalized())) < 1e-7);
        }
    }
}

TEST_CASE("a warm start polishes to the same foot point and the one-shot call agrees", "[spline][closest]") {
    const HierarchicalSurface head = makeGenericHead();
    const ClosestParameterFinder finder(head);
    const SurfacePoint s = head.evaluate(0.37, 0.55);
    const Vec3 p = s.position + 1.5 * s.normal;
    const ClosestParameterResult warm = finder.polish(p, Vec2(0.35, 0.53));
    const ClosestParameterResult once = closestParameter(head, p);
    CHECK(parameterGap(warm.uv, Vec2(0.37, 0.55)) < 1e-9);
    CHECK(parameterGap(once.uv, warm.uv) < 1e-9);
    CHECK(warm.distance == Approx(1.5).margin(1e-9));
    // Periodic wrap: a start just left of the seam reaches a foot point just right of it.
    const SurfacePoint seam = head.evaluate(0.01, 0.5);
    const ClosestParameterResult wrapped = finder.polish(seam.position + 0.5 * seam.normal, Vec2(0.98, 0.5));
    CHECK(parameterGap(wrapped.uv, Vec2(0.01, 0.5)) < 1e-9);
    CHECK(wrapped.uv.x() >= 0.0);
    CHECK(wrapped.uv.x() < 1.0);
}

TEST_CASE("points around the crown project across the pole from a start at the pole", "[spline][closest]") {
    const HierarchicalSurface head = makeGenericHead();
    const ClosestParameterFinder finder(head);
    for (double u : {0.1, 0.3, 0.55, 0.8})
        for (double v : {0.97, 0.99}) {
            const SurfacePoint s = head.evaluate(u, v);
            const Vec3 p = s.position + 1.0 * s.normal;
            // Started at the pole on the far side: the descent must cross the pole to reach (u, v).
            const ClosestParameterResult r = finder.polish(p, Vec2(u + 0.5 - std::floor(u + 0.5), 1.0));
            INFO("u " << u << " v " << v);
            CHECK(r.distance == Approx(1.0).margin(1e-7));
            CHECK(parameterGap(r.uv, Vec2(u, v)) < 1e-6);
        }
}

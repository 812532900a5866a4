#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "methods/inverse_square_interpolation.h"

using namespace likeness;
using namespace likeness::methods;

TEST_CASE("inverse-square interpolation reproduces the dowel lengths at the dowels", "[forensic][cylinder]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-80.0, 80.0), len(2.0, 25.0);
    std::vector<WeightedDowel> dowels;
    for (int i = 0; i < 32; ++i)
        dowels.push_back({Vec3(coord(rng), coord(rng), coord(rng)),
                          Vec3(coord(rng), coord(rng), coord(rng)).normalized(), len(rng)});
    for (const WeightedDowel& d : dowels) {
        const InterpolatedDisplacement s = inverseSquareDisplacement(d.base, dowels);
        CHECK(s.length == Approx(d.length).epsilon(1e-12));
        CHECK((s.direction - d.direction).norm() < 1e-12);
        // Just beside the dowel its own weight dominates: the length and direction are continuous there.
        const InterpolatedDisplacement near = inverseSquareDisplacement(d.base + Vec3(1e-4, 0, 0), dowels);
        CHECK(near.length == Approx(d.length).epsilon(1e-4));
        CHECK((near.direction - d.direction).norm() < 1e-4);
    }
}

TEST_CASE("inverse-square interpolation follows the thesis's two formulas between dowels", "[forensic][cylinder]") {
    // Two dowels 10 mm and 20 mm from x: weights 1/100 and 1/400.
    const std::vector<WeightedDowel> dowels{{Vec3(10, 0, 0), Vec3::UnitX(), 4.0},
                                            {Vec3(0, 20, 0), Vec3::UnitY(), 14.0}};
    const InterpolatedDisplacement s = inverseSquareDisplacement(Vec3::Zero(), dowels);
    CHECK(s.length == Approx((4.0 / 100 + 14.0 / 400) / (1.0 / 100 + 1.0 / 400)));
    CHECK((s.direction - Vec3(1.0 / 100, 1.0 / 400, 0).normalized()).norm() < 1e-12);
    // The length is a weighted mean: never outside the dowels' range.
    for (double t = -50; t <= 50; t += 5) {
        const double l = inverseSquareDisplacement(Vec3(t, t, 3), dowels).length;
        CHECK(l >= 4.0 - 1e-12);
        CHECK(l <= 14.0 + 1e-12);
    }
    // Opposite directions at equal distances cancel: no direction.
    const std::vector<WeightedDowel> opposed{{Vec3(5, 0, 0), Vec3::UnitX(), 1.0},
                                             {Vec3(-5, 0, 0), -Vec3::UnitX(), 3.0}};
    const InterpolatedDisplacement c = inverseSquareDisplacement(Vec3::Zero(), opposed);
    CHECK(c.direction.norm() == 0.0);
    CHECK(c.length == Approx(2.0));
}

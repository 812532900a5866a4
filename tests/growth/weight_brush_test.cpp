// The brush: vertices in a radius equal a brute-force search, each mode's effect, only the vertices inside
// touched, undo, and the sparse layer under it.
#include <random>

#include <catch2/catch.hpp>

#include "growth/weight_brush.h"
#include "growth_fixtures.h"

using namespace likeness;
using namespace likeness::growth;

TEST_CASE("a sparse layer stores what is set, in blocks only where needed", "[growth][brush]") {
    SparseWeights w(1000);
    CHECK(w.blockCount() == 0);
    w.set(5, 0.0f);
    CHECK(w.blockCount() == 0);
    w.set(5, 0.5f);
    w.set(999, 1.0f);
    w.set(70, 0.25f);
    CHECK(w.get(5) == 0.5f);
    CHECK(w.get(6) == 0.0f);
    CHECK(w.blockCount() == 3);
    CHECK(w.nonZeroCount() == 3);
    std::vector<int> order;
    w.forEach([&](int v, float) { order.push_back(v); });
    CHECK(order == std::vector<int>{5, 70, 999});
    w.set(70, 0.0f);
    w.compact();
    CHECK(w.blockCount() == 2);
    CHECK(w.get(999) == 1.0f);
    w.clear();
    CHECK(w.nonZeroCount() == 0);
}

TEST_CASE("verticesWithin equals a brute-force search", "[growth][brush]") {
    const mesh::TriangleMesh m = test::sphere(5, 100.0);
    const WeightBrush brush(m);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> r(2.0, 40.0);
    for (int k = 0; k < 20; ++k) {
        const Vec3 c = m.positions[static_cast<std::size_t>(rng() % m.vertexCount())] + Vec3(0.3, -0.2, 0.1);
        const double radius = r(rng);
        std::vector<int> brute;
        for (std::size_t v = 0; v < m.vertexCount(); ++v)
            if ((m.positions[v] - c).squaredNorm() <= radius * radius) brute.push_back(static_cast<int>(v));
        CHECK(brush.verticesWithin(c, radius) == brute);
    }
}

TEST_CASE("brush modes add, subtract, smooth and erase within the radius only, and undo", "[growth][brush]") {
    const mesh::TriangleMesh m = test::sphere(5, 100.0);
    const WeightBrush brush(m);
    SparseWeights layer(m.vertexCount());
    BrushDab dab;
    dab.center = m.positions[0];
    dab.radiusMm = 15.0;
    dab.strength = 0.6;
    dab.falloff = BrushFalloff::Linear;
    const auto added = brush.apply(layer, dab);
    REQUIRE(added.size() > 20);
    for (const WeightChange& c : added) {
        const double d = (m.positions[static_cast<std::size_t>(c.vertex)] - dab.center).norm();
        CHECK(d <= 15.0);
        CHECK(c.after == Approx(0.6 * (1.0 - d / 15.0)).margin(1e-6));
    }
    CHECK(layer.nonZeroCount() == added.size());  // nothing outside the dab
    CHECK(layer.get(0) == Approx(0.6f));
    // Adding twice saturates at 1 at the centre.
    dab.strength = 1.0;
    dab.falloff = BrushFalloff::Constant;
    brush.apply(layer, dab);
    CHECK(layer.get(0) == 1.0f);
    // Subtract below zero clamps.
    dab.mode = BrushMode::Subtract;
    dab.radiusMm = 5.0;
    const auto sub = brush.apply(layer, dab);
    for (const WeightChange& c : sub) CHECK(c.after == 0.0f);
    // Weights outside [0, 1] (moving least squares) are not clamped by a stroke going the other way.
    SparseWeights wide(m.vertexCount());
    wide.set(0, -0.25f);
    wide.set(1, 1.5f);
    BrushDab both{m.positions[0], 1e-3, 0.1, BrushMode::Add, BrushFalloff::Constant};
    brush.apply(wide, both);
    CHECK(wide.get(0) == Approx(-0.15f));
    both.center = m.positions[1];
    both.mode = BrushMode::Subtract;
    brush.apply(wide, both);
    CHECK(wide.get(1) == Approx(1.4f));
    // Smoothing a step edge: values move towards their neighbours' mean, the range shrinks, nothing
    // outside the radius changes.
    SparseWeights step(m.vertexCount());
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        if (m.positions[v].x() > m.positions[0].x()) step.set(static_cast<int>(v), 1.0f);
    const SparseWeights original = step;
    BrushDab smooth{m.positions[0], 20.0, 1.0, BrushMode::Smooth, BrushFalloff::Constant};
    const auto smoothed = brush.apply(step, smooth);
    CHECK(smoothed.size() > 5);
    for (const WeightChange& c : smoothed) {
        CHECK(c.after > 0.0f);
        CHECK(c.after < 1.0f);
        CHECK((m.positions[static_cast<std::size_t>(c.vertex)] - smooth.center).norm() <= 20.0);
    }
    WeightBrush::undo(step, smoothed);
    for (int v = 0; v < static_cast<int>(m.vertexCount()); ++v) REQUIRE(step.get(v) == original.get(v));
    // Erase at full strength clears the dab.
    BrushDab erase{m.positions[0], 30.0, 1.0, BrushMode::Erase, BrushFalloff::Constant};
    brush.apply(layer, erase);
    for (int v : brush.verticesWithin(erase.center, 30.0)) CHECK(layer.get(v) == 0.0f);
}

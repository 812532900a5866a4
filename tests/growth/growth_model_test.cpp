// Equations 1-3 on analytic cases: a sphere with one landmark, pure expansion along the normals and pure
// shift along Δl; backwards-then-forwards; the no-growth mask; the compiled and the per-vertex routes.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "growth/automatic_weights.h"
#include "growth/growth_model.h"
#include "growth_fixtures.h"

using namespace likeness;
using namespace likeness::growth;

namespace {

// Weights of one landmark: expansion and shift both from the Wendland falloff over 60 mm, scaled.
GrowthWeights oneLandmarkWeights(const mesh::TriangleMesh& m, const GrowthLandmark& l, double e, double s) {
    AutoWeightOptions o;
    o.radiusMm = 60.0;
    const GrowthWeights base = automaticWeights(m, std::span(&l, 1), o);
    GrowthWeights w;
    w.vertexCount = m.vertexCount();
    LandmarkWeights& layers = w.addLayers(l.name, l.vertex);
    base.layers[0].shift.forEach([&](int v, float x) {
        layers.expansion.set(v, static_cast<float>(e * x));
        layers.shift.set(v, static_cast<float>(s * x));
    });
    return w;
}

}  // namespace

TEST_CASE("pure expansion moves every weighted vertex along its normal by exactly g_e · E", "[growth][model]") {
    const mesh::TriangleMesh m = test::sphere(4, 50.0);
    const Vec3 delta(1.0, 2.0, 3.0);
    const GrowthLandmark l = test::landmarkAt(m, 0, delta);
    const GrowthWeights w = oneLandmarkWeights(m, l, 0.8, 0.0);
    const GrowResult r = growMesh(m, std::span(&l, 1), w, {6.0, 12.0, Interpolation::Linear});
    REQUIRE(r.growth.size() == 1);
    const Vec3& nl = r.normals[0];
    CHECK(std::abs(r.growth[0].expansion - delta.dot(nl)) < 1e-12);
    CHECK(r.growth[0].expansion > 0.0);  // the landmark moves outwards
    std::size_t weighted = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const double E = w.layers[0].expansion.get(static_cast<int>(v));
        const Vec3 moved = r.mesh.positions[v] - m.positions[v];
        CHECK((moved - r.normals[v] * (r.growth[0].expansion * E)).norm() < 1e-12);
        CHECK(std::abs(moved.norm() - std::abs(r.growth[0].expansion) * E) < 1e-12);
        weighted += E > 0.0;
    }
    CHECK(weighted > 100);
    CHECK(weighted < m.vertexCount());
}

TEST_CASE("a landmark moving inwards gives a negative expansion that pulls its region in", "[growth][model]") {
    const mesh::TriangleMesh m = test::sphere(3, 50.0);
    const GrowthLandmark l = test::landmarkAt(m, 5, -3.0 * m.positions[5].normalized());
    const GrowthWeights w = oneLandmarkWeights(m, l, 1.0, 0.0);
    const GrowResult r = growMesh(m, std::span(&l, 1), w, {6.0, 12.0, Interpolation::Linear});
    CHECK(r.growth[0].expansion == Approx(-3.0).margin(0.02));
    CHECK((r.mesh.positions[5] - m.positions[5]).dot(m.positions[5].normalized()) < -2.9);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) CHECK(r.mesh.positions[v].norm() <= 50.0 + 1e-9);
}

TEST_CASE("pure shift translates every vertex by Δl · S", "[growth][model]") {
    const mesh::TriangleMesh m = test::sphere(4, 50.0);
    const Vec3 delta(-2.0, 0.5, 4.0);
    const GrowthLandmark l = test::landmarkAt(m, 7, delta);
    const GrowthWeights w = oneLandmarkWeights(m, l, 0.0, 1.0);
    const GrowResult r = growMesh(m, std::span(&l, 1), w, {6.0, 12.0, Interpolation::Linear});
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const double S = w.layers[0].shift.get(static_cast<int>(v));
        CHECK((r.mesh.positions[v] - m.positions[v] - delta * S).norm() < 1e-12);
    }
    CHECK((r.mesh.positions[7] - m.positions[7] - delta).norm() < 1e-12);  // S = 1 at the landmark
}

TEST_CASE("shift-only growth backwards then forwards returns the mesh within 1e-9", "[growth][model]") {
    const mesh::TriangleMesh m = test::sphere(4, 80.0);
    std::vector<GrowthLandmark> ls;
    for (int v : {0, 40, 400, 1500, 2200})
        ls.push_back(
            {"l" + std::to_string(v),
             v,
             {{6.0, m.positions[v]}, {9.0, m.positions[v] * 1.04}, {12.0, m.positions[v] * 1.1 + Vec3(1, 2, 3)}},
             std::nullopt});
    AutoWeightOptions o;
    o.radiusMm = 90.0;
    const GrowthWeights w = automaticWeights(m, ls, o);
    for (Interpolation mode : {Interpolation::Linear, Interpolation::Smooth}) {
        const GrowResult younger = growMesh(m, ls, w, {10.3, 6.5, mode});
        const GrowResult back = growMesh(younger.mesh, ls, w, {6.5, 10.3, mode});
        double worst = 0.0, moved = 0.0;
        for (std::size_t v = 0; v < m.vertexCount(); ++v) {
            worst = std::max(worst, (back.mesh.positions[v] - m.positions[v]).norm());
            moved = std::max(moved, (younger.mesh.positions[v] - m.positions[v]).norm());
        }
        CHECK(moved > 1.0);
        CHECK(worst < 1e-9);
    }
}

TEST_CASE("masked vertices never move; the per-vertex route equals the compiled one", "[growth][model]") {
    const mesh::TriangleMesh m = test::sphere(3, 40.0);
    std::vector<GrowthLandmark> ls = {test::landmarkAt(m, 0, Vec3(1, 1, 1), "a"),
                                      test::landmarkAt(m, 9, Vec3(0, -2, 1), "b")};
    AutoWeightOptions o;
    o.radiusMm = 50.0;
    o.expansionShare = 0.4;
    GrowthWeights w = automaticWeights(m, ls, o);
    w.noGrowth.assign(m.vertexCount(), 0);
    for (std::size_t v = 0; v < m.vertexCount(); v += 3) w.noGrowth[v] = 1;
    const GrowResult r = growMesh(m, ls, w, {6.0, 12.0, Interpolation::Linear});
    std::vector<Vec3> direct = m.positions;
    std::vector<int> all(m.vertexCount());
    for (std::size_t v = 0; v < all.size(); ++v) all[v] = static_cast<int>(v);
    growVertices(m.positions, r.normals, w, r.growth, all, direct);
    std::size_t moved = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        if (w.noGrowth[v]) CHECK(r.mesh.positions[v] == m.positions[v]);
        CHECK((direct[v] - r.mesh.positions[v]).norm() < 1e-12);
        moved += r.mesh.positions[v] != m.positions[v];
    }
    CHECK(moved > m.vertexCount() / 4);
}

TEST_CASE("growMesh refuses weights for another mesh or an unknown landmark", "[growth][model]") {
    const mesh::TriangleMesh m = test::sphere(2, 40.0);
    const GrowthLandmark l = test::landmarkAt(m, 0, Vec3(1, 0, 0));
    GrowthWeights w;
    w.vertexCount = m.vertexCount() + 1;
    CHECK_THROWS_WITH(growMesh(m, std::span(&l, 1), w, {6, 12, Interpolation::Linear}), Catch::Contains("vertices"));
    w.vertexCount = m.vertexCount();
    w.addLayers("menton", 0);
    CHECK_THROWS_WITH(growMesh(m, std::span(&l, 1), w, {6, 12, Interpolation::Linear}), Catch::Contains("menton"));
}

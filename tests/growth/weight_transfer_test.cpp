// Transfer Weights: onto the same mesh it is the identity; onto a moved, scaled copy it recovers the
// alignment; onto another tessellation it interpolates a smooth layer.
#include <cmath>

#include <catch2/catch.hpp>

#include "growth/automatic_weights.h"
#include "growth/weight_transfer.h"
#include "growth_fixtures.h"

using namespace likeness;
using namespace likeness::growth;

namespace {

GrowthWeights painted(const mesh::TriangleMesh& m) {
    std::vector<GrowthLandmark> ls;
    for (int v : {0, 1, 2, 3, 4, 5}) ls.push_back(test::landmarkAt(m, v, Vec3::Zero(), "l" + std::to_string(v)));
    AutoWeightOptions o;
    o.radiusMm = 45.0;
    o.expansionShare = 0.3;
    GrowthWeights w = automaticWeights(m, ls, o);
    w.noGrowth.assign(m.vertexCount(), 0);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) w.noGrowth[v] = m.positions[v].y() < -30.0;
    return w;
}

std::map<std::string, int> sameVertices(const GrowthWeights& w) {
    std::map<std::string, int> out;
    for (const LandmarkWeights& l : w.layers) out[l.landmark] = l.vertex;
    return out;
}

double largestDifference(const GrowthWeights& a, const GrowthWeights& b) {
    double worst = 0.0;
    for (std::size_t k = 0; k < a.layers.size(); ++k)
        for (int v = 0; v < static_cast<int>(a.vertexCount); ++v) {
            worst = std::max(
                worst, static_cast<double>(std::abs(a.layers[k].expansion.get(v) - b.layers[k].expansion.get(v))));
            worst = std::max(worst, static_cast<double>(std::abs(a.layers[k].shift.get(v) - b.layers[k].shift.get(v))));
        }
    return worst;
}

}  // namespace

TEST_CASE("transfer onto the same mesh is the identity", "[growth][transfer]") {
    const mesh::TriangleMesh m = test::sphere(4, 50.0);
    const GrowthWeights w = painted(m);
    for (bool withLandmarks : {true, false}) {
        const TransferResult r =
            transferWeights(m, w, m, withLandmarks ? sameVertices(w) : std::map<std::string, int>{});
        CHECK(r.landmarkPairs == (withLandmarks ? 6 : 0));
        CHECK(r.coverage == 1.0);
        CHECK(r.residualMaxMm < 1e-9);
        CHECK(largestDifference(r.weights, w) < 1e-6);
        CHECK(r.weights.noGrowth == w.noGrowth);
        for (std::size_t k = 0; k < w.layers.size(); ++k) CHECK(r.weights.layers[k].vertex == w.layers[k].vertex);
    }
}

TEST_CASE("transfer onto a rotated, scaled, moved copy recovers the alignment and the weights", "[growth][transfer]") {
    const mesh::TriangleMesh m = test::sphere(4, 50.0);
    const GrowthWeights w = painted(m);
    mesh::TriangleMesh copy = m;
    const Mat3 R = Eigen::AngleAxisd(0.4, Vec3(0.2, 1.0, -0.3).normalized()).toRotationMatrix();
    for (Vec3& p : copy.positions) p = 1.2 * (R * p) + Vec3(10, -5, 30);
    const TransferResult r = transferWeights(m, w, copy, sameVertices(w));
    CHECK(r.landmarkRmsMm < 1e-6);
    CHECK(r.residualRmsMm < 1e-6);
    CHECK(r.transform.scale.x() == Approx(1.0 / 1.2).epsilon(1e-9));
    CHECK(largestDifference(r.weights, w) < 1e-5);
}

TEST_CASE("transfer onto another tessellation interpolates a smooth layer and reports coverage", "[growth][transfer]") {
    const mesh::TriangleMesh from = test::sphere(4, 50.0);
    mesh::TriangleMesh to = test::sphere(3, 50.0);
    for (Vec3& p : to.positions) p = Eigen::AngleAxisd(0.05, Vec3::UnitZ()) * p;  // vertices off the painted ones
    GrowthWeights w;
    w.vertexCount = from.vertexCount();
    LandmarkWeights& l = w.addLayers("ramp", 0);
    for (std::size_t v = 0; v < from.vertexCount(); ++v)
        l.shift.set(static_cast<int>(v), static_cast<float>(0.5 * (1.0 + from.positions[v].x() / 50.0)));
    const TransferResult r = transferWeights(from, w, to, {});
    CHECK(r.coverage == 1.0);
    CHECK(r.residualMaxMm < 0.5);  // chordal gap between the two tessellations
    for (std::size_t v = 0; v < to.vertexCount(); ++v)
        CHECK(r.weights.layers[0].shift.get(static_cast<int>(v)) ==
              Approx(0.5 * (1.0 + to.positions[v].x() / 50.0)).margin(0.01));
    CHECK(r.weights.layers[0].vertex >= 0);
    // A far-away part of the new mesh is not covered and gets no weights.
    mesh::TriangleMesh far = to;
    for (std::size_t v = 0; v < far.vertexCount(); ++v)
        if (far.positions[v].z() > 40.0) far.positions[v] *= 1.5;
    TransferOptions o;
    o.iterations = 0;
    const TransferResult partial = transferWeights(from, w, far, {}, o);
    CHECK(partial.coverage < 1.0);
    CHECK(partial.coverage > 0.8);
}

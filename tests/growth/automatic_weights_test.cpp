// Automatic weights: geodesic and edge-path distances against great circles and Bellman-Ford, falloff shapes, the
// radius, and the partition of unity where it is declared.
#include <cmath>

#include <catch2/catch.hpp>

#include "growth/automatic_weights.h"
#include "growth/geodesic_distance.h"
#include "growth/growth_model.h"
#include "growth_fixtures.h"

using namespace likeness;
using namespace likeness::growth;

namespace {

std::vector<GrowthLandmark> spread(const mesh::TriangleMesh& m, std::initializer_list<int> vertices) {
    std::vector<GrowthLandmark> ls;
    for (int v : vertices) ls.push_back(test::landmarkAt(m, v, Vec3::Zero(), "l" + std::to_string(v)));
    return ls;
}

}  // namespace

TEST_CASE("geodesic distances on a sphere follow the great circle within 2 %; edge paths overestimate",
          "[growth][weights]") {
    const mesh::TriangleMesh m = test::sphere(5, 100.0);
    const GeodesicDistance geodesic(m);
    const Vec3 p0 = m.positions[0].normalized();
    for (bool edgesOnly : {false, true}) {
        const auto d = geodesic.from(0, 120.0, edgesOnly);
        std::size_t far = 0, count = 0;
        double previous = 0.0, ratioSum = 0.0, worst = 0.0;
        for (const auto& [v, dist] : d) {
            const Vec3& p = m.positions[static_cast<std::size_t>(v)];
            const double arc = 100.0 * std::acos(std::clamp(p0.dot(p.normalized()), -1.0, 1.0));
            CHECK(dist >= (p - m.positions[0]).norm() - 1e-9);  // never below the chord
            CHECK(dist <= 120.0);
            CHECK(dist >= previous);  // settled in ascending order
            previous = dist;
            far += arc > 100.0;
            if (arc > 10.0) {
                ratioSum += dist / arc;
                worst = std::max(worst, dist / arc);
                ++count;
            }
        }
        CHECK(far > 0);
        CHECK(d.size() < m.vertexCount());
        const double mean = ratioSum / static_cast<double>(count);
        if (edgesOnly) {
            CHECK(mean > 1.05);  // the zig-zag the unfolding removes
        } else {
            CHECK(mean < 1.01);
            CHECK(worst < 1.02);
        }
    }
}

TEST_CASE("edge-only distances equal Bellman-Ford relaxation over every edge", "[growth][weights]") {
    const mesh::TriangleMesh m = test::sphere(3, 50.0);
    const GeodesicDistance geodesic(m);
    const auto& adj = geodesic.adjacency();
    std::vector<double> ref(m.vertexCount(), 1e300);
    ref[17] = 0.0;
    for (bool changed = true; changed;) {
        changed = false;
        for (int a = 0; a < static_cast<int>(m.vertexCount()); ++a)
            for (int b : adj.of(a)) {
                const double via = ref[a] + (m.positions[a] - m.positions[b]).norm();
                if (via < ref[b] - 1e-12) {
                    ref[b] = via;
                    changed = true;
                }
            }
    }
    const auto d = geodesic.from(17, 45.0, true);
    std::size_t inside = 0;
    for (double r : ref) inside += r <= 45.0;
    CHECK(d.size() == inside);
    for (const auto& [v, dist] : d) CHECK(dist == Approx(ref[static_cast<std::size_t>(v)]).epsilon(1e-12));
}

TEST_CASE("falloff shapes are 1 at the landmark, 0 at the radius and decreasing", "[growth][weights]") {
    for (Falloff f : {Falloff::Wendland, Falloff::Smooth, Falloff::Linear, Falloff::Gaussian, Falloff::Inverse}) {
        CHECK(falloffWeight(f, 0.0) >= 1.0);
        CHECK(falloffWeight(f, 1.0) == 0.0);
        CHECK(falloffWeight(f, 1.5) == 0.0);
        double previous = falloffWeight(f, 0.0);
        for (double t = 0.01; t < 1.0; t += 0.01) {
            CHECK(falloffWeight(f, t) < previous);
            previous = falloffWeight(f, t);
        }
        CHECK(parseFalloff(falloffName(f), "x") == f);
    }
}

TEST_CASE("automatic weights normalised everywhere are a partition of unity wherever a landmark reaches",
          "[growth][weights]") {
    const mesh::TriangleMesh m = test::sphere(4, 80.0);
    const auto ls = spread(m, {0, 3, 7, 11, 500, 1200, 2000});
    AutoWeightOptions o;
    o.radiusMm = 70.0;
    o.normalisation = Normalisation::Everywhere;
    o.expansionShare = 0.25;
    const GrowthWeights w = automaticWeights(m, ls, o);
    REQUIRE(w.layers.size() == ls.size());
    std::size_t reached = 0, overlapped = 0;
    for (int v = 0; v < static_cast<int>(m.vertexCount()); ++v) {
        double sum = 0.0;
        int count = 0;
        for (const LandmarkWeights& l : w.layers) {
            sum += l.expansion.get(v) + l.shift.get(v);
            count += l.shift.get(v) > 0.0f;
            CHECK(l.expansion.get(v) == Approx(l.shift.get(v) / 3.0).margin(1e-6));  // share 0.25
        }
        if (count == 0) continue;
        ++reached;
        overlapped += count > 1;
        CHECK(sum == Approx(1.0).margin(1e-5));
    }
    CHECK(overlapped > 100);
    CHECK(reached < m.vertexCount());  // the radius leaves some of the sphere unreached
}

TEST_CASE(
    "automatic weights normalised where overlapping sum to at most 1, exactly 1 where the falloffs "
    "overlap beyond 1, and respect each landmark's radius",
    "[growth][weights]") {
    const mesh::TriangleMesh m = test::sphere(4, 80.0);
    auto ls = spread(m, {0, 3, 7});
    ls[1].radiusMm = 20.0;
    AutoWeightOptions o;
    o.radiusMm = 100.0;
    const GrowthWeights w = automaticWeights(m, ls, o);
    const GeodesicDistance geodesic(m);
    std::vector<double> raw(m.vertexCount(), 0.0);  // Σ of the falloffs, from the distances directly
    for (const GrowthLandmark& l : ls)
        for (const auto& [u, d] : geodesic.from(l.vertex, l.radiusMm.value_or(100.0)))
            raw[static_cast<std::size_t>(u)] += falloffWeight(Falloff::Wendland, d / l.radiusMm.value_or(100.0));
    std::size_t full = 0;
    for (int v = 0; v < static_cast<int>(m.vertexCount()); ++v) {
        double sum = 0.0;
        for (const LandmarkWeights& l : w.layers) {
            sum += l.shift.get(v);
            CHECK(l.expansion.get(v) == 0.0f);
        }
        CHECK(sum <= 1.0 + 1e-6);
        if (raw[static_cast<std::size_t>(v)] >= 1.0) {
            CHECK(sum == Approx(1.0).margin(1e-5));
            ++full;
        } else {
            CHECK(sum == Approx(raw[static_cast<std::size_t>(v)]).margin(1e-5));
        }
    }
    CHECK(full >= ls.size());  // at least the landmark vertices, where their own falloff is 1
    // Landmark 1's radius: nothing stored beyond 20 mm of edge path.
    const auto reach = geodesic.from(ls[1].vertex, 20.0);
    CHECK(w.layers[1].shift.nonZeroCount() <= reach.size());
    CHECK(w.layers[1].shift.get(ls[1].vertex) > 0.0f);
}

TEST_CASE("moving least squares weights sum to one and reproduce an affine growth exactly", "[growth][weights]") {
    const mesh::TriangleMesh m = test::sphere(4, 80.0);
    Mat3 A;
    A << 1.10, 0.03, 0.00, -0.02, 1.06, 0.04, 0.01, 0.00, 1.12;
    const Vec3 t(1.5, -2.0, 0.5);
    std::vector<GrowthLandmark> ls;
    for (int v = 0; v < static_cast<int>(m.vertexCount()); v += 97) {
        const Vec3& p = m.positions[static_cast<std::size_t>(v)];
        ls.push_back({"l" + std::to_string(v), v, {{6.0, p}, {12.0, A * p + t}}, std::nullopt});
    }
    AutoWeightOptions o;
    o.radiusMm = 110.0;
    o.linearPrecision = true;
    o.ridge = 1e-12;
    o.minimumWeight = 0.0;
    const GrowthWeights w = automaticWeights(m, ls, o);
    double worstSum = 0.0;
    bool negative = false;
    for (int v = 0; v < static_cast<int>(m.vertexCount()); ++v) {
        double sum = 0.0;
        for (const LandmarkWeights& l : w.layers) {
            sum += l.shift.get(v);
            negative |= l.shift.get(v) < 0.0f;
        }
        worstSum = std::max(worstSum, std::abs(sum - 1.0));
    }
    CHECK(worstSum < 1e-5);
    CHECK(negative);  // linear precision needs some negative weights
    const GrowResult r = growMesh(m, ls, w, {6.0, 12.0, Interpolation::Linear});
    double worst = 0.0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        worst = std::max(worst, (r.mesh.positions[v] - (A * m.positions[v] + t)).norm());
    CHECK(worst < 1e-4);  // float weights: about 1e-7 of the 10 mm displacement
    // The normalised falloff (Shepard) does not: its error is millimetres.
    o.linearPrecision = false;
    o.normalisation = Normalisation::Everywhere;
    const GrowResult shepard = growMesh(m, ls, automaticWeights(m, ls, o), {6.0, 12.0, Interpolation::Linear});
    double shepardWorst = 0.0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        shepardWorst = std::max(shepardWorst, (shepard.mesh.positions[v] - (A * m.positions[v] + t)).norm());
    CHECK(shepardWorst > 0.5);
}

// The growth model on real growth data (../shared/data/growth-heads: expected heads at 6 and 12 years, same
// vertex order): 20 landmarks with their true age-12 positions and automatic weights bring the age-6 head
// within 1 mm of the age-12 head on average; Transfer Weights from the boy onto the girl.
#include <filesystem>

#include <catch2/catch.hpp>

#include "../mesh/test_meshes.h"
#include "growth/automatic_weights.h"
#include "growth/growth_model.h"
#include "growth/weight_transfer.h"
#include "mesh/mesh_reader.h"
#include "shared_data.h"

using namespace likeness;
using namespace likeness::growth;

namespace {

// The heads in mm (scales from the data's README) with faces flipped outwards.
mesh::TriangleMesh head(const std::string& file, double scale) {
    mesh::ReadOptions o;
    o.scale = scale;
    mesh::TriangleMesh m = mesh::readMesh(likeness::testing::sharedDataFile("growth-heads/" + file), o);
    for (Vec3i& f : m.faces) std::swap(f[1], f[2]);
    return m;
}

// 20 vertices spread over the head: the nose tip, then each next vertex the farthest from those picked.
std::vector<int> spread(const mesh::TriangleMesh& m, int k) {
    std::vector<double> d(m.vertexCount(), 1e300);
    std::vector<int> picked = {13838};
    while (static_cast<int>(picked.size()) < k) {
        for (std::size_t v = 0; v < m.vertexCount(); ++v)
            d[v] = std::min(d[v], (m.positions[v] - m.positions[static_cast<std::size_t>(picked.back())]).norm());
        picked.push_back(static_cast<int>(std::max_element(d.begin(), d.end()) - d.begin()));
    }
    return picked;
}

double meanError(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]).norm();
    return s / static_cast<double>(a.size());
}

}  // namespace

TEST_CASE(
    "growth heads: 20 landmarks and interpolating moving-least-squares weights grow 6 to 12 within 1 mm "
    "on average, every landmark onto its target",
    "[growth][shared]") {
    for (const auto& [who, k6, k12] : {std::tuple{"Boy", 15259.0, 16293.2}, std::tuple{"Girl", 14988.1, 15963.3}}) {
        const mesh::TriangleMesh at6 = head(std::string("Expected") + who + "_6_00.obj", k6);
        const mesh::TriangleMesh at12 = head(std::string("Expected") + who + "_12_00.obj", k12);
        std::vector<GrowthLandmark> ls;
        for (int v : spread(at6, 20))
            ls.push_back({"v" + std::to_string(v),
                          v,
                          {{6.0, at6.positions[static_cast<std::size_t>(v)]},
                           {12.0, at12.positions[static_cast<std::size_t>(v)]}},
                          std::nullopt});
        AutoWeightOptions o;
        o.radiusMm = 170.0;  // about 3 times the covering radius of the 20 landmarks (the benchmark's tuning)
        o.linearPrecision = true;
        o.falloff = Falloff::Inverse;  // unbounded at each landmark: the weights interpolate
        const GrowResult r = growMesh(at6, ls, automaticWeights(at6, ls, o), {6.0, 12.0, Interpolation::Linear});
        const double none = meanError(at6.positions, at12.positions);
        const double grown = meanError(r.mesh.positions, at12.positions);
        INFO(who << ": no growth " << none << " mm, grown " << grown << " mm");
        CHECK(none > 5.0);
        CHECK(grown < 1.0);
        for (const GrowthLandmark& l : ls)  // every landmark reaches its age-12 position
            CHECK((r.mesh.positions[static_cast<std::size_t>(l.vertex)] - l.keyframes[1].position).norm() < 1e-3);
    }
}

TEST_CASE("growth heads: weights painted on the boy transfer onto the girl", "[growth][shared][transfer]") {
    const mesh::TriangleMesh boy = head("ExpectedBoy_6_00.obj", 15259.0);
    const mesh::TriangleMesh girl = head("ExpectedGirl_6_00.obj", 14988.1);
    std::vector<GrowthLandmark> ls;
    for (int v : spread(boy, 10))
        ls.push_back({"v" + std::to_string(v), v, {{6.0, boy.positions[static_cast<std::size_t>(v)]}}, std::nullopt});
    AutoWeightOptions o;
    o.radiusMm = 80.0;
    const GrowthWeights painted = automaticWeights(boy, ls, o);
    std::map<std::string, int> onGirl;  // the same anatomical vertices (dense correspondence)
    for (const GrowthLandmark& l : ls) onGirl[l.name] = l.vertex;
    const TransferResult r = transferWeights(boy, painted, girl, onGirl);
    CHECK(r.coverage > 0.99);
    CHECK(r.residualRmsMm < 2.0);
    CHECK(r.landmarkRmsMm < 5.0);
    // The girl's vertex i is the boy's vertex i: its transferred weights stay close to the painted ones.
    double worst = 0.0, mean = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < ls.size(); ++k)
        for (int v = 0; v < static_cast<int>(girl.vertexCount()); v += 7) {
            const double d = std::abs(r.weights.layers[k].shift.get(v) - painted.layers[k].shift.get(v));
            worst = std::max(worst, d);
            mean += d;
            ++n;
        }
    CHECK(mean / static_cast<double>(n) < 0.02);
    CHECK(worst < 0.5);
}

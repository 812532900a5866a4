#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "evaluation/evaluation.h"
#include "forensic/forensic_fixtures.h"
#include "mesh/mesh_reader.h"
#include "raycast/raycast_fixtures.h"
#include "shared_data.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::evaluation;

namespace {

// Level 6: 81 920 faces, edges ~0.94 mm at r = 50, facets within 0.003 mm of the sphere.
constexpr int kLevel = 6;

const mesh::TriangleMesh& sphere50() {
    static const mesh::TriangleMesh m = testing::icosphere(kLevel, 50.0);
    return m;
}

}  // namespace

TEST_CASE("concentric spheres: every figure is the radius difference", "[forensic][evaluation]") {
    const mesh::TriangleMesh& truth = sphere50();
    const double radius = GENERATE(53.0, 47.0, 52.0);
    const double gap = radius - 50.0;
    // A scaled copy: its facets are parallel to the truth's, so the distance is exact up to the facets' tilt.
    const mesh::TriangleMesh recon = testing::icosphere(kLevel, radius);
    const Evaluation e = evaluateReconstruction(recon, truth, nullptr);
    INFO("radius " << radius);
    REQUIRE(e.regions.size() == 1);
    CHECK_FALSE(e.faceRegion);
    CHECK(e.regions[0].name == "all");
    for (const DistanceStatistics* s : {&e.regions[0].truthToReconstruction, &e.regions[0].reconstructionToTruth}) {
        CHECK(s->meanAbsolute == Approx(std::abs(gap)).margin(1e-3));
        CHECK(s->rms == Approx(std::abs(gap)).margin(1e-3));
        CHECK(s->median == Approx(std::abs(gap)).margin(1e-3));
        CHECK(s->p95 == Approx(std::abs(gap)).margin(1e-3));
        CHECK(s->max == Approx(std::abs(gap)).margin(1e-3));
        CHECK(s->signedMean == Approx(gap).margin(1e-3));  // positive: the reconstruction is outside
        CHECK(s->within2_5mm == (std::abs(gap) <= 2.5 ? 1.0 : 0.0));
        CHECK(s->within5mm == 1.0);
    }
    CHECK(e.regions[0].truthToReconstruction.area == Approx(truth.area()));
    CHECK(e.regions[0].reconstructionToTruth.area == Approx(recon.area()));
    CHECK(e.regions[0].symmetricMean == Approx(std::abs(gap)).margin(1e-3));
}

TEST_CASE("a sphere against a displaced copy matches the analytic distribution", "[forensic][evaluation]") {
    // Truth: radius r at the origin; reconstruction: the same sphere moved by delta < r. By Archimedes'
    // theorem the height along the shift is uniform over the area, which makes |d| uniform on [0, delta]
    // in both directions: mean and median delta/2, p95 0.95 delta, max delta, rms delta/sqrt(3), share
    // within t = t/delta; signed mean -delta²/(3r) from the truth, +delta²/(3r) from the reconstruction.
    const double r = 50.0, delta = 4.0;
    mesh::TriangleMesh recon = sphere50();
    for (Vec3& p : recon.positions) p += Vec3(delta, 0.0, 0.0);
    const Evaluation e = evaluateReconstruction(recon, sphere50(), nullptr);
    const RegionEvaluation& all = e.regions.at(0);
    for (const DistanceStatistics* s : {&all.truthToReconstruction, &all.reconstructionToTruth}) {
        CHECK(s->meanAbsolute == Approx(delta / 2).margin(5e-3));
        CHECK(s->median == Approx(delta / 2).margin(1e-2));
        CHECK(s->p95 == Approx(0.95 * delta).margin(1e-2));
        CHECK(s->max == Approx(delta).margin(1e-2));
        CHECK(s->rms == Approx(delta / std::sqrt(3.0)).margin(5e-3));
        CHECK(s->within2_5mm == Approx(2.5 / delta).margin(3e-3));
        CHECK(s->within5mm == 1.0);
    }
    CHECK(all.truthToReconstruction.signedMean == Approx(-delta * delta / (3 * r)).margin(3e-3));
    CHECK(all.reconstructionToTruth.signedMean == Approx(delta * delta / (3 * r)).margin(3e-3));
    CHECK(all.symmetricMean == Approx(delta / 2).margin(5e-3));
}

TEST_CASE("a face region restricts each direction to its own surface", "[forensic][evaluation]") {
    // Truth: a sphere around the synthetic skull's face; the reconstruction adds a far sheet behind the head,
    // outside the region, which must not count in either direction.
    const mesh::TriangleMesh truth = testing::icosphere(5, 100.0, Vec3(0, 0, 20));
    mesh::TriangleMesh recon = testing::icosphere(5, 103.0, Vec3(0, 0, 20));
    const std::size_t base = recon.positions.size();
    for (const Vec3& p : {Vec3(-40, -40, -150), Vec3(40, -40, -150), Vec3(0, 40, -150)}) recon.positions.push_back(p);
    recon.faces.emplace_back(static_cast<int>(base), static_cast<int>(base + 1), static_cast<int>(base + 2));
    const FaceRegion region(test::syntheticLandmarks());
    const Evaluation e = evaluateReconstruction(recon, truth, &region);
    CHECK(e.faceRegion);
    REQUIRE(e.regions.size() >= 2);
    CHECK(e.regions[0].name == "face");
    CHECK(e.regions[0].truthToReconstruction.meanAbsolute == Approx(3.0).margin(2e-3));
    CHECK(e.regions[0].reconstructionToTruth.max == Approx(3.0).margin(2e-3));
    CHECK(e.regions[0].truthToReconstruction.area < 0.5 * truth.area());
    double subArea = 0.0;
    for (std::size_t i = 1; i < e.regions.size(); ++i) {
        INFO(e.regions[i].name);
        CHECK(e.regions[i].symmetricMean == Approx(3.0).margin(2e-3));
        subArea += e.regions[i].truthToReconstruction.area;
    }
    // Every sample of the region belongs to one sub-region (all six groups have landmarks).
    CHECK(e.regions.size() == 7);
    CHECK(subArea == Approx(e.regions[0].truthToReconstruction.area));
    // Without the region the sheet (~150 mm from the truth) dominates the maximum.
    const Evaluation all = evaluateReconstruction(recon, truth, nullptr);
    CHECK(all.regions[0].reconstructionToTruth.max > 40.0);

    const Json j = evaluationToJson(e);
    CHECK(j["region"] == "face");
    CHECK(j["regions"][0]["truth_to_reconstruction"]["mean_abs_mm"].get<double>() ==
          Approx(e.regions[0].truthToReconstruction.meanAbsolute));
    CHECK(j["regions"].size() == e.regions.size());
}

TEST_CASE("evaluation errors name the surface", "[forensic][evaluation][errors]") {
    using Catch::Matchers::Contains;
    EvaluationOptions o;
    o.truthName = "truth.ply";
    o.reconstructionName = "recon.ply";
    CHECK_THROWS_WITH(evaluateReconstruction(sphere50(), mesh::TriangleMesh{}, nullptr, o), Contains("truth.ply"));
    CHECK_THROWS_WITH(evaluateReconstruction(mesh::TriangleMesh{}, sphere50(), nullptr, o), Contains("recon.ply"));
    // A small sphere far behind the synthetic face: nothing of it lies in the region.
    const mesh::TriangleMesh away = testing::icosphere(2, 10.0, Vec3(0, 0, -300));
    const FaceRegion region(test::syntheticLandmarks());
    CHECK_THROWS_WITH(evaluateReconstruction(sphere50(), away, &region, o),
                      Contains("truth.ply") && Contains("face region"));
}

TEST_CASE("mean skin against itself and against the mean skull (shared data)", "[evaluation][shared]") {
    const std::string dir = likeness::testing::sharedDataFile("mean-skull-skin");
    const mesh::TriangleMesh skin = mesh::readMesh(dir + "/skin.obj");
    const mesh::TriangleMesh skull = mesh::readMesh(dir + "/skull.obj");
    EvaluationOptions everything;
    everything.outerSurfacesOnly = false;
    const Evaluation self = evaluateReconstruction(skin, skin, nullptr, everything);
    CHECK(self.regions[0].symmetricMean < 1e-9);
    CHECK(self.regions[0].truthToReconstruction.max < 1e-9);
    // Outer surfaces only: the same on both sides, so still zero.
    const Evaluation outer = evaluateReconstruction(skin, skin, nullptr);
    CHECK(outer.regions[0].symmetricMean < 1e-9);
    REQUIRE(outer.truthOuter);
    CHECK(outer.truthOuter->outerFaces < outer.truthOuter->faces);
    // The skull as a "reconstruction" of the skin: the face is missing by the tissue depth, inside the skin
    // (README: skin-to-skull distances 3.5 / 10.5 / 24 mm at the 5th / 50th / 95th percentile, by vertex).
    EvaluationOptions coarse;
    coarse.sampling.spacing = 3.0;  // loose figures, so a quicker sampling will do
    const Evaluation bone = evaluateReconstruction(skull, skin, nullptr, coarse);
    const DistanceStatistics& t = bone.regions[0].truthToReconstruction;
    CHECK(t.median > 6.0);
    CHECK(t.median < 15.0);
    CHECK(t.signedMean < -5.0);  // the skull lies inside the skin
    CHECK(t.within2_5mm < 0.1);
}

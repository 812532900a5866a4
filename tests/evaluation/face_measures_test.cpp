// Seed 000's Table I measures: on concentric spheres the faces' distances scale with the radius; the
// catalogues' pairs are chosen in order; a missing pair gives no measure.
#include <catch2/catch.hpp>

#include "evaluation/face_measures.h"
#include "raycast/raycast_fixtures.h"

using namespace likeness;
using namespace likeness::evaluation;

TEST_CASE("Table I measures on a sphere skull and a sphere face", "[forensic][measures]") {
    const double r = 60.0, depth = 8.0;
    const raycast::RayScene face(testing::icosphere(6, r + depth));
    const auto at = [&](const char* name, Vec3 dir) {
        dir.normalize();
        return MeasureLandmark{name, r * dir, dir};
    };
    std::vector<MeasureLandmark> rhine{at("supraglabella", {0, 0.8, 1}), at("beneath-chin", {0, -1, 0.3}),
                                       at("zygomatic-arch-l", {1, 0.05, 0.2}), at("zygomatic-arch-r", {-1, 0.05, 0.2}),
                                       at("glabella", {0, 0.6, 1})};
    const std::vector<const raycast::RayScene*> faces{&face};
    const std::vector<FaceMeasure> m = tableOneMeasures(rhine, faces);
    REQUIRE(m.size() == 2);
    CHECK(m[0].name == "facial length");
    CHECK(m[0].from == "supraglabella");  // Rhine's pair comes first
    CHECK(m[1].to == "zygomatic-arch-r");
    for (const FaceMeasure& x : m) {
        REQUIRE(x.facesMm.size() == 1);
        REQUIRE(x.facesMm[0]);
        // Radial dowels on concentric spheres: the face's chord is the skull's scaled by (r + d) / r, up to
        // the facets of the face sphere (edges ~1.1 mm, sagitta < 0.01 mm).
        CHECK(*x.facesMm[0] == Approx(x.skullMm * (r + depth) / r).margin(0.02));
    }
    // Without directions the face point is the nearest one: the same on a sphere.
    for (MeasureLandmark& l : rhine) l.direction.reset();
    const std::vector<FaceMeasure> nearest = tableOneMeasures(rhine, faces);
    CHECK(*nearest[0].facesMm[0] == Approx(*m[0].facesMm[0]).margin(0.02));

    // Helmer's names: glabella – gnathion; no zygomatic pair, so one measure.
    std::vector<MeasureLandmark> helmer{at("glabella", {0, 0.6, 1}), at("gnathion", {0, -1, 0.5}),
                                        at("lateral-zygomatic-l", {1, 0, 0.3})};
    const std::vector<FaceMeasure> h = tableOneMeasures(helmer, faces);
    REQUIRE(h.size() == 1);
    CHECK(h[0].to == "gnathion");
    CHECK(h[0].skullMm == Approx((helmer[0].position - helmer[1].position).norm()));
}

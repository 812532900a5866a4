#include <catch2/catch.hpp>

#include <random>

#include "core/error.h"
#include "evaluation/face_region.h"
#include "forensic/forensic_fixtures.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::evaluation;

namespace {

// A point given in the region's own frame (up, anterior, lateral coordinates, mm).
Vec3 inFrame(const FaceRegion& r, double up, double anterior, double lateral) {
    return up * r.up() + anterior * r.anterior() + lateral * r.lateral();
}

}  // namespace

TEST_CASE("the face frame follows the landmarks", "[forensic][region]") {
    const std::vector<FaceLandmark> l = test::syntheticLandmarks();
    const FaceRegion r(l);
    const Vec3 up = Vec3(0, 120, 10).normalized();  // beneath-chin (0,-60,80) -> supraglabella (0,60,90)
    CHECK((r.up() - up).norm() < 1e-12);
    CHECK((r.lateral() - Vec3(1, 0, 0)).norm() < 1e-12);  // the pairs are mirror images in x
    CHECK((r.anterior() - Vec3(1, 0, 0).cross(up)).norm() < 1e-12);
    CHECK(r.anterior().z() > 0.99);
}

TEST_CASE("the face region's bounds are the documented planes", "[forensic][region]") {
    const FaceRegion r(test::syntheticLandmarks());
    // Bounds along each axis of the frame, from the landmarks and the default margins.
    const Vec3 chin(0, -60, 80), glabellaTop(0, 60, 90), glenoid(0, 25, -10);
    const double bottom = r.up().dot(chin) - 15.0, top = r.up().dot(glabellaTop) + 15.0;
    const double back = r.anterior().dot(glenoid) + 10.0;
    const double half = 65.0 + 10.0;  // zygomatic arches at x = ±65, 10 mm margin; midline x = 0
    const double u = 0.5 * (bottom + top), a = back + 60.0;
    CHECK(r.contains(inFrame(r, u, a, 0.0)));
    CHECK(r.contains(inFrame(r, bottom + 0.01, a, 0.0)));
    CHECK_FALSE(r.contains(inFrame(r, bottom - 0.01, a, 0.0)));
    CHECK(r.contains(inFrame(r, top - 0.01, a, 0.0)));
    CHECK_FALSE(r.contains(inFrame(r, top + 0.01, a, 0.0)));
    CHECK(r.contains(inFrame(r, u, back + 0.01, 0.0)));
    CHECK_FALSE(r.contains(inFrame(r, u, back - 0.01, 0.0)));
    CHECK(r.contains(inFrame(r, u, a, half - 0.01)));
    CHECK(r.contains(inFrame(r, u, a, -half + 0.01)));
    CHECK_FALSE(r.contains(inFrame(r, u, a, half + 0.01)));
    CHECK_FALSE(r.contains(inFrame(r, u, a, -half - 0.01)));

    FaceRegionOptions wide;
    wide.verticalMargin = 30.0;
    const FaceRegion w(test::syntheticLandmarks(), wide);
    CHECK(w.contains(inFrame(w, top + 10.0, a, 0.0)));
}

TEST_CASE("sub-regions are the groups of the nearest landmarks", "[forensic][region]") {
    const FaceRegion r(test::syntheticLandmarks());
    REQUIRE(r.subRegions().size() == 6);
    const Vec3 out = 8.0 * r.anterior();  // a little in front of each landmark, as the skin is
    CHECK(r.subRegion(Vec3(0, 62, 90) + out) == FaceSubRegion::Forehead);
    CHECK(r.subRegion(Vec3(25, 70, 80) + out) == FaceSubRegion::Forehead);
    CHECK(r.subRegion(Vec3(-20, 45, 88) + out) == FaceSubRegion::Orbits);
    CHECK(r.subRegion(Vec3(45, 35, 70) + out) == FaceSubRegion::Orbits);
    CHECK(r.subRegion(Vec3(0, 20, 100) + out) == FaceSubRegion::Nose);
    CHECK(r.subRegion(Vec3(-35, 10, 75) + out) == FaceSubRegion::Cheeks);
    CHECK(r.subRegion(Vec3(0, -12, 95) + out) == FaceSubRegion::Mouth);
    CHECK(r.subRegion(Vec3(0, -45, 93) + out) == FaceSubRegion::Chin);
    CHECK(r.subRegion(Vec3(0, 0, -100)) == std::nullopt);  // behind the face
    CHECK(faceSubRegionName(FaceSubRegion::Cheeks) == "cheeks");

    // Only the groups with landmarks exist: the required set alone has forehead, nose, cheeks and chin.
    std::vector<FaceLandmark> required;
    for (const FaceLandmark& l : test::syntheticLandmarks())
        for (const std::string& n : FaceRegion::requiredLandmarks())
            if (l.name == n) required.push_back(l);
    REQUIRE(required.size() == FaceRegion::requiredLandmarks().size());
    CHECK(FaceRegion(required).subRegions() == std::vector<FaceSubRegion>{FaceSubRegion::Forehead, FaceSubRegion::Nose,
                                                                          FaceSubRegion::Cheeks, FaceSubRegion::Chin});
}

TEST_CASE("the region is the same after a rigid motion of landmarks and points", "[forensic][region]") {
    const std::vector<FaceLandmark> l = test::syntheticLandmarks();
    const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
    const Vec3 t(12.0, -130.0, 47.0);
    std::vector<FaceLandmark> moved = l;
    for (FaceLandmark& m : moved) m.position = R * m.position + t;
    const FaceRegion a(l), b(moved);
    std::mt19937 rng(7u);
    std::uniform_real_distribution<double> s(-120.0, 120.0);
    int inside = 0;
    for (int i = 0; i < 4000; ++i) {
        const Vec3 x(s(rng), s(rng), s(rng));
        const Vec3 y = R * x + t;
        REQUIRE(a.contains(x) == b.contains(y));
        REQUIRE(a.subRegion(x) == b.subRegion(y));
        inside += a.contains(x) ? 1 : 0;
    }
    CHECK(inside > 200);
    CHECK(inside < 3000);
}

TEST_CASE("a landmark set without the required names is refused, naming them", "[forensic][region][errors]") {
    using Catch::Matchers::Contains;
    std::vector<FaceLandmark> l;
    for (const FaceLandmark& p : test::syntheticLandmarks())
        if (p.name != "supraglenoid-r" && p.name != "beneath-chin") l.push_back(p);
    CHECK_THROWS_AS(FaceRegion(l, {}, "case.json"), Error);
    CHECK_THROWS_WITH(FaceRegion(l, {}, "case.json"),
                      Contains("case.json") && Contains("supraglenoid-r") && Contains("beneath-chin"));
    std::vector<FaceLandmark> flat = test::syntheticLandmarks();
    for (FaceLandmark& p : flat) p.position = Vec3(0, p.position.y(), 0);  // everything on one line
    CHECK_THROWS_AS(FaceRegion(flat), Error);
}

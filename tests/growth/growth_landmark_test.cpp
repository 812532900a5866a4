// Keyframe interpolation: linear and smooth through the keyframes, backwards = -forwards, monotone smooth
// segments, extrapolation by the end velocity.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "growth/growth_landmark.h"

using namespace likeness;
using namespace likeness::growth;

namespace {

GrowthLandmark threeAges() {
    return {"nasion", 0, {{6.0, Vec3(0, 0, 0)}, {9.0, Vec3(3, 1, 0)}, {12.0, Vec3(4, 4, -2)}}, std::nullopt};
}

}  // namespace

TEST_CASE("positionAt passes through every keyframe in both interpolations", "[growth][landmark]") {
    const GrowthLandmark l = threeAges();
    for (Interpolation mode : {Interpolation::Linear, Interpolation::Smooth})
        for (const Keyframe& k : l.keyframes) CHECK((positionAt(l, k.age, mode) - k.position).norm() < 1e-12);
}

TEST_CASE("linear interpolation is piecewise linear and extrapolates the end segments", "[growth][landmark]") {
    const GrowthLandmark l = threeAges();
    CHECK((positionAt(l, 7.5, Interpolation::Linear) - Vec3(1.5, 0.5, 0)).norm() < 1e-12);
    CHECK((positionAt(l, 10.5, Interpolation::Linear) - Vec3(3.5, 2.5, -1)).norm() < 1e-12);
    CHECK((positionAt(l, 13.5, Interpolation::Linear) - Vec3(4.5, 5.5, -3)).norm() < 1e-12);
    CHECK((positionAt(l, 3.0, Interpolation::Linear) - Vec3(-3, -1, 0)).norm() < 1e-12);
    CHECK(coversAges(l, 6.0, 12.0));
    CHECK_FALSE(coversAges(l, 6.0, 13.0));
}

TEST_CASE("growth vectors backwards are exactly minus forwards", "[growth][landmark]") {
    const GrowthLandmark l = threeAges();
    for (Interpolation mode : {Interpolation::Linear, Interpolation::Smooth}) {
        const Vec3 forwards = growthVector(l, 7.3, 11.1, mode);
        const Vec3 backwards = growthVector(l, 11.1, 7.3, mode);
        CHECK(forwards == -backwards);
        CHECK(growthVector(l, 8.0, 8.0, mode).norm() == 0.0);
    }
}

TEST_CASE("smooth interpolation stays monotone per coordinate and differs from linear inside a segment",
          "[growth][landmark]") {
    const GrowthLandmark l = threeAges();  // y rises 0 -> 1 -> 4, z falls 0 -> 0 -> -2
    double previousY = -1.0, previousZ = 1.0;
    for (double age = 6.0; age <= 12.0; age += 0.05) {
        const Vec3 p = positionAt(l, age, Interpolation::Smooth);
        CHECK(p.y() >= previousY - 1e-12);
        CHECK(p.z() <= previousZ + 1e-12);
        CHECK(p.z() <= 1e-12);  // no overshoot above the flat first segment
        previousY = p.y();
        previousZ = p.z();
    }
    CHECK((positionAt(l, 10.5, Interpolation::Smooth) - positionAt(l, 10.5, Interpolation::Linear)).norm() > 0.05);
}

TEST_CASE("a single keyframe gives no growth; interpolation names parse", "[growth][landmark]") {
    const GrowthLandmark one{"sella", 0, {{8.0, Vec3(1, 2, 3)}}, std::nullopt};
    CHECK(growthVector(one, 6.0, 12.0, Interpolation::Smooth).norm() == 0.0);
    CHECK(parseInterpolation("smooth", "x") == Interpolation::Smooth);
    CHECK_THROWS_WITH(parseInterpolation("cubic", "file.json"),
                      Catch::Contains("file.json") && Catch::Contains("cubic"));
}

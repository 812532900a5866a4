// The Frankfurt horizontal (frankfurt_horizontal.h): on a synthetic block skull whose orbit floors and ear
// openings are at known places, orbitale and porion are found there, a known pitch of the skull is measured and
// levelled back, and implausible or missing estimates are not used; on cthead (shared data) turning the input
// frame by a known pitch changes the estimate by that pitch and leaves the levelled frame where it was.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "forensic/frankfurt_horizontal.h"
#include "forensic/rhine_placement.h"
#include "volume/extract_isosurface.h"
#include "volume/read_volume.h"
#include "volume/tissue_surface.h"
#include "shared_data.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

// The block skull, mm, in the anatomical frame (+X the subject's left, +Y up, +Z anterior), from voxels of 2 mm
// across and 1 mm up and along: a block |x| <= 60, |y| <= 40, −75 <= z <= 20 (its surfaces half a voxel out: the
// face at z = 20.5, the sides at |x| = 61); two orbits 16 <= |x| <= 50, 0 <= y <= 35, 40 mm deep, their floor
// (y = −0.5) dropping 15 mm behind a 4 mm rim, as an orbit floor dips behind the margin; and, with `ears`, a round
// ear opening in each side, radius 5 mm and 7 mm deep, its centre 5.5 mm below the orbit floor and 78 mm behind
// the face.
constexpr double kFaceZ = 20.5, kOrbitFloorY = -0.5, kSideX = 61.0;
constexpr double kEarY = -6.0, kEarZ = -58.0, kEarRadius = 5.0;

mesh::TriangleMesh makeBlockSkull(bool ears) {
    const Vec3 origin(-66.0, -45.0, -80.0), spacing(2.0, 1.0, 1.0);
    volume::Volume v(Vec3i(67, 91, 106), spacing, origin);
    for (int k = 0; k < v.nz(); ++k)
        for (int j = 0; j < v.ny(); ++j)
            for (int i = 0; i < v.nx(); ++i) {
                const Vec3 p = origin + spacing.cwiseProduct(Vec3(i, j, k));
                const double x = std::abs(p.x()), y = p.y(), z = p.z();
                const bool block = x <= 60 && std::abs(y) <= 40 && z >= -75 && z <= 20;
                const bool orbit = x >= 15 && x <= 50 && z >= -20 && y <= 35 && y >= (z >= 17 ? 0 : -15);
                const bool ear = ears && x >= 54 && std::hypot(y - kEarY, z - kEarZ) <= kEarRadius;
                v.at(i, j, k) = block && !orbit && !ear ? 1.0f : 0.0f;
            }
    volume::IsosurfaceOptions o;
    o.isoValue = 0.5;
    o.closeBorders = true;
    return volume::extractIsosurface(v, o);
}

// The skull turned about its x axis through the orbit rims' edge by `degrees`, positive the face up.
mesh::TriangleMesh pitched(mesh::TriangleMesh m, double degrees) {
    const Vec3 pivot(0.0, kOrbitFloorY, kFaceZ);
    const Mat3 R = Eigen::AngleAxisd(-degrees * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix();
    for (Vec3& p : m.positions) p = pivot + R * (p - pivot);
    return m;
}

// The block skull turned by `degrees`, made once per test run (a model takes a few tenths of a second).
const SkullModel& blockSkull(double degrees, bool ears = true) {
    static std::map<std::pair<double, bool>, std::unique_ptr<SkullModel>> made;
    std::unique_ptr<SkullModel>& model = made[{degrees, ears}];
    if (!model) model = std::make_unique<SkullModel>(pitched(makeBlockSkull(ears), degrees));
    return *model;
}

// The orbits of the block skull as the Rhine orbit rule would report them (a little inside the opening).
std::array<OrbitOutline, 2> blockOrbits() {
    const OrbitOutline o{32.5, 15.0, 50.0, 35.2, 0.2};
    return {o, o};
}

// The Frankfurt estimate of a block skull.
FrankfurtEstimate estimate(const SkullModel& skull, const FrankfurtOptions& options = {}) {
    return estimateFrankfurtHorizontal(ProjectionRays(skull, {}), blockOrbits(), kFaceZ, options);
}

// The angle of the rotation a × bᵀ, degrees.
double degreesApart(const Mat3& a, const Mat3& b) {
    return Eigen::AngleAxisd(a * b.transpose()).angle() * 180.0 / M_PI;
}

}  // namespace

TEST_CASE("Frankfurt horizontal of a block skull: orbitale on the orbit floor, porion over the ear opening",
          "[frankfurt]") {
    const FrankfurtEstimate fh = estimate(blockSkull(0.0));
    REQUIRE(fh.found);
    CHECK(fh.failure.empty());
    CHECK(!fh.applied);  // the placement decides that
    for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1.0 : -1.0;
        REQUIRE(fh.orbitale[side]);
        REQUIRE(fh.porion[side]);
        const Vec3 o = *fh.orbitale[side], p = *fh.porion[side];
        std::printf("block skull %s: orbitale (%.2f %.2f %.2f), porion (%.2f %.2f %.2f)\n",
                    side == 0 ? "left" : "right", o.x(), o.y(), o.z(), p.x(), p.y(), p.z());
        CHECK(s * o.x() > 15.0);
        CHECK(s * o.x() < 50.0);
        CHECK(std::abs(o.y() - kOrbitFloorY) < 1.0);
        CHECK(std::abs(o.z() - kFaceZ) < 1.0);
        CHECK(std::abs(s * p.x() - kSideX) < 1.0);  // on the opening's edge, which the voxel surface bevels
        CHECK(std::abs(p.y() - (kEarY + kEarRadius + 0.5)) < 1.0);  // the bone just above the opening
        CHECK(std::abs(p.z() - kEarZ) < 1.0);
    }
    // Orbit floor and ear opening's top are level to within a voxel: 1.5 mm over 78 mm, 1.1 degrees.
    std::printf("block skull: pitch %.2f deg\n", fh.inputPitchDeg);
    CHECK(std::abs(fh.inputPitchDeg) < 1.2);
}

TEST_CASE("Frankfurt horizontal: a block skull turned by a known pitch is measured so and levelled back",
          "[frankfurt]") {
    const FrankfurtEstimate reference = estimate(blockSkull(0.0));
    REQUIRE(reference.found);
    for (const double turn : {8.0, -5.0}) {
        INFO("turned " << turn << " degrees");
        const FrankfurtEstimate fh = estimate(blockSkull(turn));
        REQUIRE(fh.found);
        std::printf("block skull turned %.0f deg: measured %.3f deg more than level\n", turn,
                    fh.inputPitchDeg - reference.inputPitchDeg);
        CHECK(std::abs(fh.inputPitchDeg - reference.inputPitchDeg - turn) < 0.2);  // measured 0.03 and 0.07
        // Levelled: in the turned frame the line of the side means is horizontal, and that frame is the level
        // skull's levelled frame (the turn undone).
        const AnatomicalFrame levelled = pitchFrame(AnatomicalFrame{}, fh.inputPitchDeg);
        const Vec3 line = 0.5 * (levelled.toLocal(*fh.orbitale[0]) + levelled.toLocal(*fh.orbitale[1]) -
                                 levelled.toLocal(*fh.porion[0]) - levelled.toLocal(*fh.porion[1]));
        CHECK(std::abs(line.y()) < 1e-9);
        CHECK(line.z() > 0.0);
        const Mat3 undo = Eigen::AngleAxisd(-turn * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix();
        CHECK(degreesApart(levelled.rotation * undo, pitchFrame(AnatomicalFrame{}, reference.inputPitchDeg).rotation) < 0.5);
    }
}

TEST_CASE("Frankfurt horizontal: an implausible estimate is refused, a missing ear opening finds nothing",
          "[frankfurt]") {
    SECTION("a pitch beyond the limit") {
        FrankfurtOptions options;
        options.maxPitchDeg = 5.0;
        const FrankfurtEstimate fh = estimate(blockSkull(8.0), options);
        CHECK(!fh.found);
        CHECK(fh.inputPitchDeg == 0.0);
        CHECK_THAT(fh.failure, Catch::Contains("implausible (pitch 7.") || Catch::Contains("implausible (pitch 8."));
        CHECK(fh.porion[0].has_value());  // what was found is still reported
        CHECK(fh.orbitale[0].has_value());
    }
    SECTION("a porion-orbitale line shorter than the limit") {
        FrankfurtOptions options;
        options.minLineMm = 90.0;
        const FrankfurtEstimate fh = estimate(blockSkull(0.0), options);
        CHECK(!fh.found);
        CHECK_THAT(fh.failure, Catch::Contains("porion-orbitale 78."));
    }
    SECTION("no ear opening") {
        const FrankfurtEstimate fh = estimate(blockSkull(0.0, false));
        CHECK(!fh.found);
        CHECK(fh.failure.empty());
        CHECK(fh.orbitale[0].has_value());
        CHECK(fh.orbitale[1].has_value());
        CHECK(!fh.porion[0].has_value());
        CHECK(!fh.porion[1].has_value());
    }
}

TEST_CASE("pitchFrame turns a frame about its left-right axis", "[frankfurt]") {
    AnatomicalFrame frame;
    frame.rotation = Eigen::AngleAxisd(0.3, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
    frame.translation = Vec3(4.0, -5.0, 6.0);
    const AnatomicalFrame turned = pitchFrame(frame, 12.0);
    const Mat3 Rx = Eigen::AngleAxisd(12.0 * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix();
    const Vec3 p(10.0, 20.0, 30.0);
    CHECK((turned.toLocal(p) - Rx * frame.toLocal(p)).norm() < 1e-12);
    CHECK(std::abs(turned.toLocal(p).x() - frame.toLocal(p).x()) < 1e-12);  // the mid-sagittal plane stays
    // Positive turns the face (+z) down: it levels a frame whose face is up by that angle.
    const Vec3 face = turned.toLocal(frame.toSkull(Vec3(0.0, 0.0, 50.0)));
    CHECK(std::abs(face.y() + 50.0 * std::sin(12.0 * M_PI / 180.0)) < 1e-12);
}

TEST_CASE("Frankfurt horizontal on cthead: turning the input frame by a known pitch changes the estimate by it",
          "[frankfurt][shared]") {
    const std::string data = likeness::testing::sharedDataFile("cthead/CThead.nhdr");
    const SkullModel skull(volume::extractBoneSurface(volume::readVolume(data), {1300.0}).mesh);
    RhinePlacementOptions options;  // cthead: superior −z, anterior −y, the subject's left −x
    options.rotation << -1, 0, 0, 0, 0, -1, 0, -1, 0;
    RhinePlacementReport level, turned;
    placeRhineDowels(skull, options, &level);
    // The input frame's face turned down by 6 degrees (the scan's frame is pitched 10.8 degrees face up). Measured:
    // the estimate 5.74 degrees less, the levelled frames 0.26 degrees apart (turns of -2 to -10 degrees: 0.16-0.33).
    // Turned the other way, face up by 4 degrees or more, the first pass finds no mandible under the second
    // molar and the placement fails: the estimate needs a first pass.
    const double turn = -6.0;
    options.rotation = Eigen::AngleAxisd(-turn * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix() * options.rotation;
    placeRhineDowels(skull, options, &turned);
    REQUIRE(level.frankfurt.applied);
    REQUIRE(turned.frankfurt.applied);
    const double measured = turned.frankfurt.inputPitchDeg - level.frankfurt.inputPitchDeg;
    const double apart = degreesApart(turned.frame.rotation, level.frame.rotation);
    std::printf("cthead turned %.0f deg: measured %.2f deg more; levelled frames %.2f deg apart\n", turn, measured,
                apart);
    CHECK(std::abs(measured - turn) < 0.5);
    CHECK(apart < 0.5);
}

// The anatomical frame from named dowels: the sample case's skull lies face towards -Y with the crown
// towards +Z (`likeness place --frame x,z,-y`); a rotated copy turns the frame with it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include <catch2/catch.hpp>

#include "forensic/anatomical_frame.h"
#include "forensic/dowel_file.h"
#include "forensic/rhine_placement.h"
#include "incomplete_skull.h"
#include "mesh/mesh_reader.h"
#include "shared_data.h"

using namespace likeness;
using namespace likeness::forensic;

TEST_CASE("The sample case's dowels give the frame x,z,-y within a few degrees", "[anatomical_frame]") {
    const DowelSet sample = readDowelFile(std::string(LIKENESS_ASSETS_DIR) + "/cases/cgal-skull/dowels.json");
    const std::optional<AnatomicalFrame> frame = anatomicalFrameFromDowels(sample);
    REQUIRE(frame);
    const Mat3* R = &frame->rotation;
    CHECK((*R * R->transpose()).isApprox(Mat3::Identity(), 1e-12));
    CHECK(R->determinant() == Approx(1.0));
    const double cos5 = std::cos(5.0 * M_PI / 180.0);
    CHECK(R->row(0).dot(Vec3::UnitX()) > cos5);   // left
    CHECK(R->row(1).dot(Vec3::UnitZ()) > cos5);   // up
    CHECK(R->row(2).dot(-Vec3::UnitY()) > cos5);  // anterior

    // Rotating the skull rotates the frame: R' = R Q^T for skull' = Q skull.
    const Mat3 Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, -1).normalized()).toRotationMatrix();
    DowelSet turned = sample;
    for (Dowel& d : turned.dowels) d.position = Q * d.position + Vec3(5, -3, 8);
    const std::optional<AnatomicalFrame> turnedFrame = anatomicalFrameFromDowels(turned);
    REQUIRE(turnedFrame);
    const Mat3* T = &turnedFrame->rotation;
    CHECK(T->isApprox(*R * Q.transpose(), 1e-9));
}

TEST_CASE("Without a bilateral pair, a brow or a chin point there is no frame", "[anatomical_frame]") {
    DowelSet set;
    const auto add = [&](const std::string& name, Vec3 p) {
        Dowel d;
        d.name = name;
        d.position = p;
        set.dowels.push_back(d);
    };
    add("glabella", Vec3(0, 60, 90));
    add("mental-eminence", Vec3(0, -40, 85));
    CHECK_FALSE(anatomicalFrameFromDowels(set));
    add("gonion-l", Vec3(50, -20, 20));
    add("gonion-r", Vec3(-50, -20, 20));
    const std::optional<AnatomicalFrame> frame = anatomicalFrameFromDowels(set);
    REQUIRE(frame);
    const Mat3* R = &frame->rotation;
    CHECK(R->row(2).dot(Vec3::UnitZ()) > 0.99);
    set.dowels.erase(set.dowels.begin());  // no brow
    CHECK_FALSE(anatomicalFrameFromDowels(set));
}

namespace {

double degreesBetween(const Vec3& a, const Vec3& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

DowelSet without(DowelSet set, std::initializer_list<std::string_view> names) {
    std::erase_if(set.dowels, [&](const Dowel& d) {
        return std::any_of(names.begin(), names.end(), [&](std::string_view n) { return d.name == n; });
    });
    return set;
}

}  // namespace

TEST_CASE("Without a chin, up is the normal of the Frankfurt horizontal through porion and orbitale",
          "[anatomical_frame][incomplete]") {
    // A skull pitched 20 degrees face down about its left-right axis, turned and moved as a scanner would.
    const Mat3 Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, -1).normalized()).toRotationMatrix();
    const Mat3 pitch = Eigen::AngleAxisd(20.0 * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix();
    DowelSet set;
    const auto add = [&](const std::string& name, Vec3 p) {
        set.dowels.push_back({.name = name, .position = Q * pitch * p + Vec3(5, -3, 8)});
    };
    add("porion-l", Vec3(60, 0, 0));
    add("porion-r", Vec3(-60, 0, 0));
    add("orbitale-l", Vec3(33, 0, 78));
    add("orbitale-r", Vec3(-33, 0, 78));
    add("glabella", Vec3(0, 30, 95));
    add("upper-lip-margin", Vec3(0, -35, 90));  // the next rule, not used
    const std::optional<DowelOrientation> o = orientFromDowels(set);
    REQUIRE(o);
    CHECK(o->upFrom == "Frankfurt");
    CHECK(degreesBetween(o->frame.up(), Q * pitch * Vec3::UnitY()) < 1e-6);
    CHECK(degreesBetween(o->frame.anterior(), Q * pitch * Vec3::UnitZ()) < 1e-6);
    CHECK(degreesBetween(o->frame.left(), Q * pitch * Vec3::UnitX()) < 1e-6);
}

// Measured: up 3.9 degrees from the whole skull's on the skull without mandible (by the upper teeth), 4.7 by the
// arch roots; anterior the same, left unchanged.
TEST_CASE(
    "Without a chin on the mean skull, up from the upper teeth or the arch roots is the whole skull's within "
    "a few degrees",
    "[anatomical_frame][incomplete][shared]") {
    const std::string path = likeness::testing::sharedDataFile("mean-skull-skin/skull.obj");
    mesh::TriangleMesh mesh = mesh::readMesh(path);
    RhinePlacementReport report;
    const DowelSet whole = placeRhineDowels(SkullModel(mesh), {}, &report);
    const std::optional<DowelOrientation> chin = orientFromDowels(whole);
    REQUIRE(chin);
    CHECK(chin->upFrom == "chin");
    const AnatomicalFrame& reference = chin->frame;

    const SkullModel noMandible(likeness::testing::withoutPart(mesh, whole, likeness::testing::MissingPart::Mandible));
    const std::vector<std::pair<std::string, DowelSet>> cases{
        {"upper teeth", placeRhineDowels(noMandible)},
        {"Frankfurt (arch roots)",
         without(whole, {"mental-eminence", "beneath-chin", "upper-lip-margin", "mid-philtrum"})}};
    for (const auto& [rule, set] : cases) {
        INFO(rule);
        const std::optional<DowelOrientation> o = orientFromDowels(set);
        REQUIRE(o);
        CHECK(o->upFrom == rule);
        const double up = degreesBetween(o->frame.up(), reference.up());
        const double front = degreesBetween(o->frame.anterior(), reference.anterior());
        std::printf("up from %s: up %.2f deg, anterior %.2f deg from the whole skull's (chin)\n", rule.c_str(), up,
                    front);
        CHECK(up < 6.0);
        CHECK(front < 6.0);
    }
}

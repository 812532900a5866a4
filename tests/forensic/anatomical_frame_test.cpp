// The anatomical frame from named dowels: the sample case's skull lies face towards -Y with the crown
// towards +Z (`likeness place --frame x,z,-y`); a rotated copy turns the frame with it.
#include <catch2/catch.hpp>

#include "forensic/anatomical_frame.h"
#include "forensic/dowel_file.h"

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

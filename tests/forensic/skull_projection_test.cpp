// Orthographic skull projections and their back-projection (seed 000, section III.A), on a sphere whose
// views are known in closed form, and the manual-placement picks file that is read off them.
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "forensic/landmark_picks.h"
#include "forensic/skull_projection.h"
#include "mesh/test_meshes.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

// A sphere of radius 50 mm around `centre` (skull coordinates).
SkullModel sphereSkull(const Vec3& centre) {
    mesh::TriangleMesh m = mesh::test::icosphere(5, 50.0);
    for (Vec3& p : m.positions) p += centre;
    return SkullModel(std::move(m));
}

}  // namespace

TEST_CASE("Each projection looks along its axis; back-projection lands on the bone and projects back", "[projection]") {
    const Vec3 centre(10, -20, 30);
    const SkullModel skull = sphereSkull(centre);
    // The frame: a quarter turn about the vertical, so the skull's +X is anterior.
    AnatomicalFrame frame;
    frame.rotation << 0, 0, -1, 0, 1, 0, 1, 0, 0;
    frame.translation = Vec3(1, 2, 3);
    const Vec3 c = frame.toLocal(centre);
    struct Expect {
        ProjectionView view;
        Vec3 towardViewer;  // local: the side of the sphere the view sees
        Vec3 right;         // local: the image's +u
    };
    for (const Expect& e : {Expect{ProjectionView::Front, Vec3::UnitZ(), Vec3::UnitX()},
                            Expect{ProjectionView::Left, Vec3::UnitX(), -Vec3::UnitZ()},
                            Expect{ProjectionView::Right, -Vec3::UnitX(), Vec3::UnitZ()},
                            Expect{ProjectionView::Below, -Vec3::UnitY(), Vec3::UnitX()}}) {
        INFO(projectionViewName(e.view));
        const SkullProjection view(skull, frame, e.view);
        const Vec2 uvCentre = view.project(centre);
        // The image point 20 mm right of the centre sees the sphere's near side there.
        const Vec2 uv = uvCentre + Vec2(20, 0);
        const auto hit = view.backProject(uv);
        REQUIRE(hit);
        const Vec3 q = frame.toLocal(*hit);
        const Vec3 expected = c + 20.0 * e.right + std::sqrt(50.0 * 50.0 - 20.0 * 20.0) * e.towardViewer;
        CHECK((q - expected).norm() < 0.1);  // the icosphere's chord error at 50 mm radius, level 5
        CHECK((view.project(*hit) - uv).norm() < 1e-9);
        // The depth image follows the sphere: between the pixel nearest the centre and the pixel 20 mm right
        // the depth grows by the sagitta difference; outside the silhouette the rays miss.
        const auto nearest = [&](const Vec2& at) {
            const Vec2 px = view.pixelOf(at);
            return std::array<int, 2>{int(std::lround(px.x())), int(std::lround(px.y()))};
        };
        const auto p0 = nearest(uvCentre), p1 = nearest(uv);
        const double r0 = (view.uvOf(p0[0], p0[1]) - uvCentre).norm(), r1 = (view.uvOf(p1[0], p1[1]) - uvCentre).norm();
        const double deeper = std::sqrt(50.0 * 50.0 - r0 * r0) - std::sqrt(50.0 * 50.0 - r1 * r1);
        CHECK(view.depth(p1[0], p1[1]) - view.depth(p0[0], p0[1]) == Approx(deeper).margin(0.1));
        const Vec2 corner = view.pixelOf(uvCentre + Vec2(45, 45));
        CHECK(std::isnan(view.depth(int(corner.x()), int(corner.y()))));
        CHECK(!view.backProject(uvCentre + Vec2(45, 45)));
        // The image has the sphere's extent plus the margins, at 0.5 mm.
        CHECK(view.width() == Approx(110.0 / 0.5 + 1).margin(2));
    }
}

TEST_CASE("A picks file round-trips and back-projects onto the skull; a pick that misses is named", "[projection]") {
    const SkullModel skull = sphereSkull(Vec3::Zero());
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("likeness-picks-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "picks.json").string();
    LandmarkPicks picks;
    picks.landmarkSet = "rhine";
    picks.how = "test";
    picks.frame.translation = Vec3(0, 5, 0);
    picks.picks = {{"nasion", ProjectionView::Front, Vec2(0, 5)}, {"gonion-l", ProjectionView::Left, Vec2(10, -25)}};
    writeLandmarkPicks(path, picks);
    const LandmarkPicks back = readLandmarkPicks(path);
    REQUIRE(back.picks.size() == 2);
    CHECK(back.picks[1].view == ProjectionView::Left);
    CHECK(back.picks[1].uv == Vec2(10, -25));
    CHECK(back.frame.translation == Vec3(0, 5, 0));
    const DowelSet set = backProjectPicks(skull, back, path);
    REQUIRE(set.dowels.size() == 2);
    // nasion: the front of the sphere on the axis (local y 5 = skull y 0); gonion-l: x > 0 side, z = -10.
    CHECK((set.dowels[0].position - Vec3(0, 0, 50)).norm() < 0.1);
    CHECK(set.dowels[1].position.x() > 35.0);
    CHECK(set.dowels[1].position.z() == Approx(-10.0).margin(1e-6));
    CHECK(set.dowels[1].position.y() == Approx(-30.0).margin(1e-6));
    for (const Dowel& d : set.dowels) CHECK(d.direction.dot(d.position.normalized()) > 0.99);

    picks.picks.push_back({"vertex", ProjectionView::Front, Vec2(80, 0)});
    writeLandmarkPicks(path, picks);
    CHECK_THROWS_WITH(backProjectPicks(skull, readLandmarkPicks(path), path),
                      Catch::Contains(path) && Catch::Contains("vertex") && Catch::Contains("misses the skull"));
    std::ofstream(path) << R"({"format": "likeness-landmark-picks/1", "frame": {"rotation": [1,0,0, 0,1,0, 0,0,2],
        "translation": [0,0,0]}, "picks": []})";
    CHECK_THROWS_WITH(readLandmarkPicks(path), Catch::Contains(path) && Catch::Contains("not a rotation"));
    std::ofstream(path) << R"({"format": "likeness-landmark-picks/1", "frame": {"rotation": [1,0,0, 0,1,0, 0,0,1],
        "translation": [0,0,0]}, "picks": [{"name": "nasion", "view": "top", "u": 0, "v": 0}]})";
    CHECK_THROWS_WITH(readLandmarkPicks(path), Catch::Contains("nasion") && Catch::Contains("top"));
    std::ofstream(path) << R"({"format": "likeness-landmark-picks/1", "frame": {"rotation": [1,0,0, 0,1,0, 0,0,1],
        "translation": [0,0,0]}, "picks": [{"name": "nasion", "view": "front", "u": "zero", "v": 0}]})";
    CHECK_THROWS_AS(readLandmarkPicks(path), Error);
    CHECK_THROWS_WITH(readLandmarkPicks(path), Catch::Contains("nasion") && Catch::Contains("expected a number"));
    std::ofstream(path) << R"({"format": "likeness-landmark-picks/1", "frame": {"rotation": [1,0,0, 0,1,0, 0,0,1],
        "translation": [0,0,0]}, "picks": [{"name": "nasion", "view": "front", "u": 0, "v": 1e999}]})";
    CHECK_THROWS_AS(readLandmarkPicks(path), Error);
    std::ofstream(path) << R"({"format": "likeness-landmark-picks/1", "frame": {"rotation": [1,0,0, 0,1,0, 0,0,1],
        "translation": [0,0,0]}, "picks": [{"name": "nasion", "view": "front", "u": 0, "v": 0},
        {"name": "nasion", "view": "left", "u": 0, "v": 0}]})";
    CHECK_THROWS_WITH(readLandmarkPicks(path), Catch::Contains("nasion") && Catch::Contains("given twice"));
    std::filesystem::remove_all(dir);
}

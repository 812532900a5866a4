// The CGAL sample skull (LIKENESS_CGAL_SKULL_MESH; it lies face towards -Y with the crown towards +Z,
// `likeness place --frame x,z,-y`) rendered off screen: upright and face on in the front view, a profile
// that differs, a plausible share of the image.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "mesh/mesh_reader.h"
#include "raycast/ray_scene.h"
#include "render/render_fixtures.h"

using namespace likeness;
using namespace likeness::render;
using namespace likeness::render::test;

TEST_CASE("The CGAL sample skull renders upright, face on, and differently in profile", "[render][gl][data]") {
    const char* path = std::getenv("LIKENESS_CGAL_SKULL_MESH");
    if (!path || !std::filesystem::exists(path)) {
        WARN("LIKENESS_CGAL_SKULL_MESH not set; skipped");
        SUCCEED("skipped");  // a skip, not a test without assertions
        return;
    }
    Scene scene;
    SceneMesh skull;
    skull.name = "skull";
    skull.mesh = std::make_shared<const mesh::TriangleMesh>(mesh::readMesh(path));
    scene.meshes.push_back(skull);
    Mat3 R;
    R << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    const AnatomicalFrame frame = AnatomicalFrame::fromRotation(R);
    const auto aim = [&](StandardView view) {
        Camera camera;
        camera.setViewport(480, 360);
        camera.lookFrom(view, frame);
        camera.fit(scene.bounds());
        return camera;
    };
    const Camera front = aim(StandardView::Front), left = aim(StandardView::Left);
    const RgbImage frontImage = capture(scene, front, 480, 360), leftImage = capture(scene, left, 480, 360);
    keep(frontImage, "cgal-skull-front");
    keep(leftImage, "cgal-skull-left");
    const RgbImage background = capture(Scene{}, front, 480, 360);
    const double frontShare = differingShare(frontImage, background), leftShare = differingShare(leftImage, background);
    CHECK(frontShare > 0.2);
    CHECK(frontShare < 0.8);
    CHECK(leftShare > 0.2);
    CHECK(leftShare < 0.8);
    CHECK(differingShare(frontImage, leftImage) > 0.15);

    // Supraglabella on the midline forehead (the sample case's dowel file): above the centre of the front
    // view and the first bone a ray through its pixel meets (the face looks at the viewer); from the back
    // the ray meets the back of the skull first.
    const Vec3 supraglabella(120.3, 37.459, 148.0);
    const raycast::RayScene rays(*skull.mesh);
    const Vec2 p = front.project(supraglabella);
    CHECK(p.y() < 180);
    CHECK(std::abs(p.x() - 240) < 10);
    CHECK((rays.intersect(castable(front.rayThrough(p))).point - supraglabella).norm() < 2.0);
    const Camera back = aim(StandardView::Back);
    CHECK((rays.intersect(castable(back.rayThrough(back.project(supraglabella)))).point - supraglabella).norm() > 50.0);
}

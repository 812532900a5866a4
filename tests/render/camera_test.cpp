// The camera without GL: standard views in the anatomical frame, fitting, orbit/pan/zoom, and the
// project → rayThrough round trip that picking relies on.
#include <catch2/catch.hpp>

#include <random>

#include "core/error.h"
#include "mesh/test_meshes.h"
#include "raycast/ray_scene.h"
#include "render/camera.h"
#include "render/render_fixtures.h"

using namespace likeness;
using namespace likeness::render;
using likeness::render::test::castable;

namespace {

// Distance from `p` to the line of `ray`.
double distanceToRay(const raycast::Ray& ray, const Vec3& p) {
    const Vec3 d = ray.direction.normalized();
    const Vec3 w = p - ray.origin;
    return (w - w.dot(d) * d).norm();
}

mesh::AxisBox box(const Vec3& lo, const Vec3& hi) {
    mesh::AxisBox b;
    b.extend(lo);
    b.extend(hi);
    return b;
}

}  // namespace

TEST_CASE("Standard views: the face towards the viewer in front, the subject's left on the image's right", "[camera]") {
    Camera camera;
    camera.setViewport(400, 300);
    camera.lookFrom(StandardView::Front);
    camera.fit(box(Vec3(-50, -50, -50), Vec3(50, 50, 50)));
    CHECK((camera.eye() - camera.target()).normalized().isApprox(Vec3::UnitZ()));
    // The subject's left (+X) appears right of centre, up (+Y) above it.
    CHECK(camera.project(Vec3(40, 0, 0)).x() > 200);
    CHECK(camera.project(Vec3(0, 40, 0)).y() < 150);

    camera.lookFrom(StandardView::Left);
    CHECK((camera.eye() - camera.target()).normalized().isApprox(Vec3::UnitX()));
    CHECK(camera.project(Vec3(0, 0, 40)).x() < 200);  // profile from the left: the face points left
    camera.lookFrom(StandardView::Right);
    CHECK(camera.project(Vec3(0, 0, 40)).x() > 200);
    camera.lookFrom(StandardView::Top);
    CHECK(camera.project(Vec3(0, 0, 40)).y() < 150);  // from above: the face at the top of the image
    camera.lookFrom(StandardView::ThreeQuarter);
    CHECK((camera.eye() - camera.target()).normalized().isApprox(Vec3(1, 0, 1).normalized()));
    CHECK(standardViewNamed("three-quarter") == StandardView::ThreeQuarter);
    CHECK(standardViewName(StandardView::Back) == "back");
    CHECK_THROWS_WITH(standardViewNamed("side"), Catch::Contains("unknown view 'side'"));
}

TEST_CASE("A skull lying face towards -Y with the crown at +Z is seen face on from the front", "[camera]") {
    // `likeness place --frame x,z,-y`: anatomical X = x, Y = z, Z = -y.
    Mat3 R;
    R << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    const AnatomicalFrame frame = AnatomicalFrame::fromRotation(R);
    CHECK(frame.up().isApprox(Vec3::UnitZ()));
    CHECK(frame.anterior().isApprox(-Vec3::UnitY()));
    CHECK(frame.left().isApprox(Vec3::UnitX()));
    Camera camera;
    camera.lookFrom(StandardView::Front, frame);
    CHECK((camera.eye() - camera.target()).normalized().isApprox(-Vec3::UnitY()));
    CHECK(camera.up().isApprox(Vec3::UnitZ()));
}

TEST_CASE("fit keeps the whole box inside the viewport and touches its edge", "[camera]") {
    for (bool orthographic : {false, true}) {
        Camera camera;
        camera.setViewport(640, 360);
        camera.setOrthographic(orthographic);
        camera.lookFrom(StandardView::ThreeQuarter);
        const mesh::AxisBox b = box(Vec3(10, -80, 5), Vec3(150, 120, 60));
        camera.fit(b, 1.0);
        double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
        for (int c = 0; c < 8; ++c) {
            const Vec3 corner((c & 1) ? b.max.x() : b.min.x(), (c & 2) ? b.max.y() : b.min.y(),
                              (c & 4) ? b.max.z() : b.min.z());
            const Vec2 p = camera.project(corner);
            minX = std::min(minX, p.x());
            maxX = std::max(maxX, p.x());
            minY = std::min(minY, p.y());
            maxY = std::max(maxY, p.y());
        }
        INFO("orthographic " << orthographic);
        CHECK(minX >= -1e-6);
        CHECK(maxX <= 640 + 1e-6);
        CHECK(minY >= -1e-6);
        CHECK(maxY <= 360 + 1e-6);
        // Tight: some corner reaches an edge.
        CHECK(std::min({minX, 640 - maxX, minY, 360 - maxY}) < 1e-3);
    }
}

TEST_CASE("project then rayThrough returns a ray through the point, perspective and orthographic", "[camera]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-60, 60);
    for (bool orthographic : {false, true}) {
        Camera camera;
        camera.setViewport(801, 603);
        camera.setOrthographic(orthographic);
        camera.lookFrom(StandardView::Front);
        camera.fit(box(Vec3(-70, -70, -70), Vec3(70, 70, 70)));
        camera.orbit(23, -17);
        camera.pan(13, -7);
        camera.zoom(1.3);
        for (int k = 0; k < 50; ++k) {
            const Vec3 p(U(rng), U(rng), U(rng));
            const raycast::Ray ray = castable(camera.rayThrough(camera.project(p)));
            INFO("orthographic " << orthographic << ", point " << p.transpose());
            CHECK(distanceToRay(ray, p) < 1e-7);
            CHECK(ray.direction.norm() == Approx(1.0));
            // The point lies between the near and far planes along the ray.
            const double t = (p - ray.origin).dot(ray.direction);
            CHECK(t > 0);
            CHECK(t < ray.tFar);
        }
    }
}

TEST_CASE("A ray through the pixel where a sphere vertex projects hits that vertex (picking)", "[camera]") {
    const mesh::TriangleMesh sphere = mesh::test::icosphere(3, 50.0);
    const raycast::RayScene scene(sphere);
    Camera camera;
    camera.setViewport(500, 400);
    camera.lookFrom(StandardView::ThreeQuarter);
    camera.fit(sphere.bounds());
    int tested = 0;
    for (const Vec3& v : sphere.positions) {
        // Vertices well on the visible side (the hit is then the vertex, not the far side).
        if ((camera.eye() - v).normalized().dot(v.normalized()) < 0.3) continue;
        const raycast::Hit hit = scene.intersect(castable(camera.rayThrough(camera.project(v))));
        REQUIRE(hit.hit);
        CHECK((hit.point - v).norm() < 1e-6);
        ++tested;
    }
    CHECK(tested > 100);
}

TEST_CASE("orbit turns about the target at a constant distance; pan follows the drag; zoom halves", "[camera]") {
    Camera camera;
    camera.setViewport(400, 400);
    camera.lookFrom(StandardView::Front);
    camera.fit(box(Vec3(-50, -50, -50), Vec3(50, 50, 50)));
    const double distance = camera.distance();
    const Vec3 eye = camera.eye();
    for (int k = 0; k < 8; ++k) camera.orbit(45, 0);
    CHECK((camera.eye() - eye).norm() < 1e-9 * distance);
    camera.orbit(90, 0);
    CHECK((camera.eye() - camera.target()).normalized().isApprox(Vec3::UnitX(), 1e-9));  // turned to the left side
    camera.orbit(0, 200);                                                                // clamped short of the pole
    CHECK((camera.eye() - camera.target()).normalized().dot(Vec3::UnitY()) == Approx(std::sin(89.0 * M_PI / 180)));
    CHECK((camera.eye() - camera.target()).norm() == Approx(distance));

    camera.lookFrom(StandardView::Front);
    const Vec3 onTarget = camera.target();
    const Vec2 before = camera.project(onTarget + Vec3(10, 5, 0));
    camera.pan(30, -20);
    const Vec2 after = camera.project(onTarget + Vec3(10, 5, 0));
    CHECK(after.x() - before.x() == Approx(30).margin(1e-6));
    CHECK(after.y() - before.y() == Approx(-20).margin(1e-6));

    camera.zoom(2.0);
    CHECK(camera.distance() == Approx(distance / 2));
}

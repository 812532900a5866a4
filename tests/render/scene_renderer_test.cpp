// Rendering synthetic scenes off screen: what lands on which pixel, translucency, dowels, control nets,
// wireframes, determinism, any image size, and the shader error path.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.h"
#include "mesh/mesh_topology.h"
#include "mesh/test_meshes.h"
#include "render/offscreen_target.h"
#include "render/render_fixtures.h"
#include "spline/control_net.h"
#include "spline/generic_head.h"
#include "spline/tessellate.h"

using namespace likeness;
using namespace likeness::render;
using namespace likeness::render::test;

namespace {

std::shared_ptr<const mesh::TriangleMesh> shared(mesh::TriangleMesh m) {
    return std::make_shared<const mesh::TriangleMesh>(std::move(m));
}

// An axis-aligned box from lo to hi (12 triangles, outward).
mesh::TriangleMesh boxMesh(const Vec3& lo, const Vec3& hi) {
    mesh::TriangleMesh m;
    for (int c = 0; c < 8; ++c)
        m.positions.emplace_back((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
    m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
               {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}

SceneMesh item(const std::string& name, mesh::TriangleMesh m, Material material, std::optional<Colour> colour = {}) {
    SceneMesh s;
    s.name = name;
    s.mesh = shared(std::move(m));
    s.material = material;
    s.colour = colour;
    return s;
}

// A bone sphere at the origin with a red box on the subject's left (+X) and a blue one above (+Y).
Scene markedSphere() {
    Scene scene;
    scene.meshes.push_back(item("sphere", mesh::test::icosphere(4, 50.0), Material::Bone));
    scene.meshes.push_back(
        item("left", boxMesh(Vec3(60, -8, -8), Vec3(76, 8, 8)), Material::Plain, Colour(0.9f, 0.1f, 0.1f)));
    scene.meshes.push_back(
        item("up", boxMesh(Vec3(-8, 60, -8), Vec3(8, 76, 8)), Material::Plain, Colour(0.1f, 0.2f, 0.9f)));
    return scene;
}

Camera aimed(const Scene& scene, StandardView view, int width, int height) {
    Camera camera;
    camera.setViewport(width, height);
    camera.lookFrom(view);
    camera.fit(scene.bounds());
    return camera;
}

bool reddish(const std::array<int, 3>& c) {
    return c[0] > 100 && c[0] > 2 * c[1] && c[0] > 2 * c[2];
}

bool bluish(const std::array<int, 3>& c) {
    return c[2] > 100 && c[2] > 2 * c[0];
}

}  // namespace

TEST_CASE("A sphere renders lit in bone colour over the background and covers a plausible share", "[render][gl]") {
    Scene scene;
    scene.meshes.push_back(item("sphere", mesh::test::icosphere(4, 50.0), Material::Bone));
    const Camera camera = aimed(scene, StandardView::Front, 320, 200);
    const RgbImage image = capture(scene, camera, 320, 200);
    keep(image, "sphere-front");
    REQUIRE(image.width == 320);
    REQUIRE(image.height == 200);
    Scene empty;
    const RgbImage background = capture(empty, camera, 320, 200);
    // The sphere's disc: about pi r^2 of the 200-pixel-high view it fills (5 % margin): ~0.35 of the image.
    const double share = differingShare(image, background);
    CHECK(share > 0.25);
    CHECK(share < 0.45);
    const auto centre = pixel(image, 160, 100);
    CHECK(centre[0] > 150);        // lit
    CHECK(centre[0] > centre[2]);  // warm off-white
    CHECK(channelDifference(pixel(image, 2, 2), pixel(background, 2, 2)) == 0);
    // The gradient background is lighter at the top.
    CHECK(pixel(background, 5, 2)[0] > pixel(background, 5, 197)[0]);
}

TEST_CASE("Markers land where the camera projects them; front and left views differ", "[render][gl]") {
    const Scene scene = markedSphere();
    const Camera front = aimed(scene, StandardView::Front, 400, 300);
    const RgbImage image = capture(scene, front, 400, 300);
    keep(image, "markers-front");
    const Vec2 left = front.project(Vec3(68, 0, 8)), up = front.project(Vec3(0, 68, 8));
    CHECK(left.x() > 200);  // the subject's left on the image's right
    CHECK(up.y() < 150);    // up at the top
    CHECK(reddish(pixel(image, static_cast<int>(left.x()), static_cast<int>(left.y()))));
    CHECK(bluish(pixel(image, static_cast<int>(up.x()), static_cast<int>(up.y()))));

    const Camera side = aimed(scene, StandardView::Left, 400, 300);
    const RgbImage profile = capture(scene, side, 400, 300);
    keep(profile, "markers-left");
    CHECK(differingShare(image, profile) > 0.05);
    // From the left the red box sits in front of the sphere's centre, in the middle of the image's width.
    const Vec2 box = side.project(Vec3(76, 0, 0)), centre = side.project(Vec3::Zero());
    CHECK(box.x() == Approx(200).margin(1));
    CHECK(centre.x() == Approx(200).margin(1));
    CHECK(reddish(pixel(profile, static_cast<int>(box.x()), static_cast<int>(box.y()))));
}

TEST_CASE("The same scene renders to the same bytes twice", "[render][gl]") {
    Scene scene = markedSphere();
    scene.meshes[0].opacity = 0.5f;
    scene.meshes[0].wireframe = true;
    const Camera camera = aimed(scene, StandardView::ThreeQuarter, 256, 192);
    const RgbImage a = capture(scene, camera, 256, 192);
    const RgbImage b = capture(scene, camera, 256, 192);
    CHECK(a.rgb == b.rgb);
}

TEST_CASE("Culled back faces change nothing on a closed outward mesh, opaque or translucent", "[render][gl]") {
    Scene scene;
    scene.meshes.push_back(item("skull", mesh::test::icosphere(3, 30.0), Material::Bone, Colour(0.2f, 0.3f, 0.9f)));
    scene.meshes.push_back(item("face", mesh::test::icosphere(4, 50.0), Material::Skin));
    scene.meshes[1].opacity = 0.5f;
    REQUIRE(mesh::isClosedOutward(*scene.meshes[0].mesh));
    const Camera camera = aimed(scene, StandardView::ThreeQuarter, 200, 160);
    const RgbImage drawn = capture(scene, camera, 200, 160);
    for (SceneMesh& m : scene.meshes) m.cullBackFaces = true;
    const RgbImage culled = capture(scene, camera, 200, 160);
    // Equal but for a few multisampled silhouette pixels a rim back face used to touch.
    CHECK(differingShare(drawn, culled) == 0.0);
    CHECK(differingShare(drawn, culled, 0) < 0.001);
    // Turned inside out, the sphere shows its far side instead: culling is really on.
    mesh::TriangleMesh flipped = *scene.meshes[0].mesh;
    for (auto& f : flipped.faces) std::swap(f[1], f[2]);
    scene.meshes[0].mesh = shared(flipped);
    CHECK(differingShare(drawn, capture(scene, camera, 200, 160)) > 0.05);
}

TEST_CASE("Frame options: one sample per pixel, and only the visible part drawn", "[render][gl]") {
    const Scene scene = markedSphere();
    const Camera camera = aimed(scene, StandardView::Front, 240, 160);
    const RgbImage multi = capture(scene, camera, 240, 160);
    FrameOptions single;
    single.multisample = false;
    const RgbImage one = capture(scene, camera, 240, 160, single);
    // The same picture but for the anti-aliased edges.
    CHECK(differingShare(multi, one, 0) > 0.0);
    CHECK(differingShare(multi, one, 60) < 0.05);
    // Only the right half drawn: it equals the full frame there; the left half is cleared to black.
    FrameOptions half;
    half.visible = std::array<int, 4>{120, 0, 120, 160};
    const RgbImage right = capture(scene, camera, 240, 160, half);
    for (int y = 0; y < 160; y += 7)
        for (int x = 0; x < 240; x += 5) {
            if (x >= 120)
                CHECK(pixel(right, x, y) == pixel(multi, x, y));
            else
                CHECK(pixel(right, x, y) == std::array<int, 3>{0, 0, 0});
        }
}

TEST_CASE("A translucent face lets the skull through; an opaque one hides it", "[render][gl]") {
    Scene scene;
    scene.meshes.push_back(item("skull", mesh::test::icosphere(3, 30.0), Material::Bone, Colour(0.2f, 0.3f, 0.9f)));
    scene.meshes.push_back(item("face", mesh::test::icosphere(4, 50.0), Material::Skin));
    const Camera camera = aimed(scene, StandardView::Front, 200, 200);

    scene.meshes[1].opacity = 1.0f;
    const RgbImage opaque = capture(scene, camera, 200, 200);
    scene.meshes[0].visible = false;
    const RgbImage faceAlone = capture(scene, camera, 200, 200);
    scene.meshes[0].visible = true;
    scene.meshes[1].opacity = 0.5f;
    const RgbImage translucent = capture(scene, camera, 200, 200);
    keep(translucent, "translucent-face");
    scene.meshes[0].visible = false;
    const RgbImage translucentAlone = capture(scene, camera, 200, 200);

    // At the centre (over the skull): opaque face = face alone; translucent face shows the blue skull.
    CHECK(channelDifference(pixel(opaque, 100, 100), pixel(faceAlone, 100, 100)) == 0);
    const auto through = pixel(translucent, 100, 100), alone = pixel(translucentAlone, 100, 100);
    CHECK(channelDifference(through, alone) > 60);
    CHECK(through[2] > alone[2]);
    // Outside the skull's disc but on the face, the skull changes nothing.
    CHECK(channelDifference(pixel(translucent, 100, 30), pixel(translucentAlone, 100, 30)) == 0);
}

TEST_CASE("Dowels: tips coloured by residual; lines from the tips to their face points", "[render][gl]") {
    Scene scene;
    scene.meshes.push_back(item("skull", mesh::test::icosphere(3, 40.0), Material::Bone));
    SceneDowel good, bad;
    good.base = Vec3(-15, 0, 37);
    good.tip = Vec3(-15, 0, 50);
    good.residualMm = 0.0;
    bad.base = Vec3(15, 0, 37);
    bad.tip = Vec3(15, 0, 50);
    bad.residualMm = 3.0;
    bad.facePoint = Vec3(15, 25, 50);
    scene.dowels = {good, bad};
    scene.dowelStyle.tipRadiusMm = 3.0;
    const Camera camera = aimed(scene, StandardView::Front, 300, 300);
    const RgbImage image = capture(scene, camera, 300, 300);
    keep(image, "dowels");
    const Vec2 g = camera.project(good.tip), b = camera.project(bad.tip);
    const auto gp = pixel(image, static_cast<int>(g.x()), static_cast<int>(g.y()));
    const auto bp = pixel(image, static_cast<int>(b.x()), static_cast<int>(b.y()));
    CHECK(gp[1] > gp[0] + 40);  // green
    CHECK(bp[0] > bp[1] + 40);  // red
    // The line runs up from the red tip: a pixel halfway along it is near white.
    const Vec2 mid = camera.project(Vec3(15, 15, 50));
    const auto lp = pixel(image, static_cast<int>(mid.x()), static_cast<int>(mid.y()));
    CHECK(std::min({lp[0], lp[1], lp[2]}) > 180);
}

TEST_CASE("Control nets and wireframes add their lines; a revision bump re-uploads the mesh", "[render][gl]") {
    spline::HierarchicalSurface head = spline::makeGenericHead();
    Scene scene;
    scene.meshes.push_back(item("face", spline::tessellate(head), Material::Skin));
    const Camera camera = aimed(scene, StandardView::Front, 320, 320);
    const RgbImage plain = capture(scene, camera, 320, 320);

    const spline::ControlNet net = spline::controlNet(head, 0);
    SceneNet drawn;
    drawn.points = net.points;
    drawn.edges = net.edges;
    drawn.colour = netColour(0);
    scene.nets.push_back(drawn);
    const RgbImage withNet = capture(scene, camera, 320, 320);
    keep(withNet, "control-net");
    CHECK(differingShare(plain, withNet) > 0.01);
    // A control point in front of the face shows as a dot of the net's colour.
    int checked = 0;
    for (const Vec3& p : net.points) {
        if ((camera.eye() - p).normalized().dot(Vec3::UnitZ()) < 0.95 || p.z() < 60) continue;
        const Vec2 px = camera.project(p);
        const auto c = pixel(withNet, static_cast<int>(px.x()), static_cast<int>(px.y()));
        CHECK(channelDifference(c, {242, 191, 51}) < 30);
        ++checked;
    }
    CHECK(checked > 0);

    scene.nets.clear();
    scene.meshes[0].wireframe = true;
    const RgbImage wire = capture(scene, camera, 320, 320);
    keep(wire, "wireframe");
    CHECK(differingShare(plain, wire) > 0.05);

    // The same mesh object edited in place: without a revision bump the old upload stays.
    scene.meshes[0].wireframe = false;
    auto edited = std::make_shared<mesh::TriangleMesh>(*scene.meshes[0].mesh);
    scene.meshes[0].mesh = edited;
    const RgbImage before = capture(scene, camera, 320, 320);
    for (Vec3& p : edited->positions) p *= 0.5;
    CHECK(capture(scene, camera, 320, 320).rgb == before.rgb);
    ++scene.meshes[0].revision;
    CHECK(differingShare(before, capture(scene, camera, 320, 320)) > 0.1);
    CHECK(renderer().cachedMeshCount() == 1);
}

TEST_CASE("Captures come at any size; an impossible size is an error", "[render][gl]") {
    const Scene scene = markedSphere();
    const Camera camera = aimed(scene, StandardView::Front, 333, 77);
    const RgbImage image = capture(scene, camera, 333, 77);
    CHECK(image.width == 333);
    CHECK(image.height == 77);
    CHECK(image.rgb.size() == 333u * 77u * 3u);
    CHECK(reddish(pixel(image, static_cast<int>(camera.project(Vec3(68, 0, 8)).x()),
                        static_cast<int>(camera.project(Vec3(68, 0, 8)).y()))));
    glContext();
    CHECK_THROWS_WITH(OffscreenTarget(1000000, 10), Catch::Contains("image size 1000000 x 10"));
}

TEST_CASE("A shader that does not compile is an Error naming its file with the compiler's log", "[render][gl]") {
    glContext();
    const std::string dir = mesh::test::tempPath("broken-shaders");
    std::filesystem::create_directories(dir);
    for (const char* name : {"background", "surface", "depth", "wire", "lines"})
        for (const char* ext : {".vert", ".frag"})
            std::filesystem::copy_file(shaderDirectory() + "/" + name + ext, dir + "/" + name + ext,
                                       std::filesystem::copy_options::overwrite_existing);
    std::ofstream(dir + "/surface.frag") << "#version 330 core\nout vec4 c;\nvoid main() { c = undeclared; }\n";
    try {
        SceneRenderer broken(dir);
        FAIL("a broken shader was accepted");
    } catch (const Error& e) {
        const std::string message = e.what();
        CHECK_THAT(message, Catch::Contains(dir + "/surface.frag: does not compile"));
        CHECK_THAT(message, Catch::Contains("undeclared"));
    }
    CHECK_THROWS_WITH(ShaderProgram::load(dir, "missing"),
                      Catch::Contains(dir + "/missing.vert: shader file not found"));
    std::filesystem::remove_all(dir);
}

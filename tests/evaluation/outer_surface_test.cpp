// The truth's outer skin: enclosed surfaces go, open and outer ones stay; the evaluation then ignores what
// lies inside the head.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "evaluation/evaluation.h"
#include "evaluation/outer_surface.h"
#include "mesh/mesh_reader.h"
#include "raycast/raycast_fixtures.h"
#include "shared_data.h"

using namespace likeness;
using namespace likeness::evaluation;

namespace {

// `outer` with `inner` appended (a surface enclosed by it).
mesh::TriangleMesh withInside(const mesh::TriangleMesh& outer, const mesh::TriangleMesh& inner) {
    mesh::TriangleMesh m = outer;
    const int base = static_cast<int>(m.positions.size());
    m.positions.insert(m.positions.end(), inner.positions.begin(), inner.positions.end());
    for (const Eigen::Vector3i& f : inner.faces) m.faces.push_back(f + Eigen::Vector3i::Constant(base));
    return m;
}

}  // namespace

TEST_CASE("an enclosed surface is not outer skin; a closed or open outer surface is", "[forensic][outer]") {
    const mesh::TriangleMesh shell = testing::icosphere(4, 50.0);
    const mesh::TriangleMesh core = testing::icosphere(3, 20.0, Vec3(5, -3, 2));
    OuterSurfaceReport r;
    const mesh::TriangleMesh outer = outerSurface(withInside(shell, core), {}, &r);
    CHECK(r.faces == static_cast<int>(shell.faceCount() + core.faceCount()));
    CHECK(r.outerFaces == static_cast<int>(shell.faceCount()));
    CHECK(r.outerArea == Approx(shell.area()).epsilon(1e-12));
    CHECK(outer.vertexCount() == shell.vertexCount());
    for (const Vec3& p : outer.positions) CHECK(p.norm() == Approx(50.0).epsilon(1e-9));

    // A cup (the lower half of a sphere): every face sees out, inside faces through the opening.
    mesh::TriangleMesh cup = shell;
    std::erase_if(cup.faces, [&](const Eigen::Vector3i& f) {
        return cup.positions[f[0]].z() + cup.positions[f[1]].z() + cup.positions[f[2]].z() > 0.0;
    });
    CHECK(outerSurface(cup, {}, &r).faceCount() == cup.faceCount());

    // An open neck: the shell without its bottom cap still hides the core (the opening is closed for the
    // test), while every face of the open shell stays.
    mesh::TriangleMesh open = shell;
    std::erase_if(open.faces, [&](const Eigen::Vector3i& f) {
        return open.positions[f[0]].z() + open.positions[f[1]].z() + open.positions[f[2]].z() < -120.0;
    });
    REQUIRE(open.faceCount() < shell.faceCount());
    outerSurface(withInside(open, core), {}, &r);
    CHECK(r.outerFaces == static_cast<int>(open.faceCount()));
}

TEST_CASE("the evaluation scores the outer surfaces only, unless told otherwise", "[forensic][outer]") {
    const mesh::TriangleMesh truth = withInside(testing::icosphere(5, 50.0), testing::icosphere(3, 20.0));
    const mesh::TriangleMesh recon = testing::icosphere(5, 52.0);
    const Evaluation outerOnly = evaluateReconstruction(recon, truth, nullptr);
    REQUIRE(outerOnly.truthOuter);
    CHECK(outerOnly.truthOuter->outerFaces == static_cast<int>(testing::icosphere(5, 50.0).faceCount()));
    CHECK(outerOnly.regions[0].truthToReconstruction.meanAbsolute == Approx(2.0).margin(2e-3));
    CHECK(outerOnly.regions[0].reconstructionToTruth.meanAbsolute == Approx(2.0).margin(2e-3));
    EvaluationOptions all;
    all.outerSurfacesOnly = false;
    const Evaluation everything = evaluateReconstruction(recon, truth, nullptr, all);
    CHECK_FALSE(everything.truthOuter);
    // The same inner sphere inside the reconstruction is left out of recon -> truth too.
    const Evaluation both = evaluateReconstruction(truth, recon, nullptr);
    REQUIRE(both.reconstructionOuter);
    CHECK(both.reconstructionOuter->outerFaces == outerOnly.truthOuter->outerFaces);
    CHECK(both.regions[0].reconstructionToTruth.meanAbsolute == Approx(2.0).margin(2e-3));
    // The inner sphere's 32 mm gap enters truth -> recon with its share of the area (4/25 · 32 / (1 + 4/25)).
    const double share = 400.0 / (2500.0 + 400.0);
    CHECK(everything.regions[0].truthToReconstruction.meanAbsolute ==
          Approx(2.0 * (1 - share) + 32.0 * share).epsilon(0.01));
}

TEST_CASE("the mean skin's outer skin leaves out the surfaces behind the lips (shared data)",
          "[evaluation][outer][shared]") {
    const std::string path = likeness::testing::sharedDataFile("mean-skull-skin/skin.obj");
    const mesh::TriangleMesh skin = mesh::readMesh(path);
    OuterSurfaceReport r;
    outerSurface(skin, {}, &r);
    INFO("outer " << r.outerFaces << " of " << r.faces << " faces, " << r.outerArea << " of " << r.area << " mm²");
    CHECK(r.outerFaces < r.faces);
    CHECK(r.outerArea > 0.85 * r.area);
}

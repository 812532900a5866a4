#include <catch2/catch.hpp>

#include <vector>

#include "core/error.h"
#include "evaluation/evaluation.h"
#include "evaluation/naive_offset.h"
#include "raycast/raycast_fixtures.h"

using namespace likeness;
using namespace likeness::evaluation;

namespace {

std::vector<OffsetDowel> axisDowels(double radius, double depth) {
    std::vector<OffsetDowel> d;
    for (int k = 0; k < 3; ++k)
        for (double s : {-1.0, 1.0}) {
            Vec3 p = Vec3::Zero();
            p[k] = s * radius;
            d.push_back({p, depth});
        }
    return d;
}

}  // namespace

TEST_CASE("a sphere offset by a constant depth is the sphere of radius r + d", "[forensic][naive]") {
    const mesh::TriangleMesh skull = testing::icosphere(4, 50.0);
    const NaiveOffsetResult r = naiveOffsetReconstruction(skull, axisDowels(50.0, 5.0));
    CHECK(r.droppedVertices == 0);
    REQUIRE(r.mesh.vertexCount() == skull.vertexCount());
    for (const Vec3& p : r.mesh.positions) CHECK(p.norm() == Approx(55.0).margin(1e-3));
    // Against a fine analytic sphere of radius 55 the offset surface is within its own tessellation error.
    const Evaluation e = evaluateReconstruction(r.mesh, testing::icosphere(6, 55.0), nullptr);
    CHECK(e.regions[0].symmetricMean < 0.1);
    CHECK(e.regions[0].truthToReconstruction.max < 0.3);
}

TEST_CASE("depths are interpolated by inverse distance", "[forensic][naive]") {
    const mesh::TriangleMesh skull = testing::icosphere(3, 50.0);
    // Two dowels on opposite vertices: each takes its own depth exactly; the equator between them the mean.
    const Vec3 top = skull.positions[0], bottom = -top;
    const std::vector<OffsetDowel> d = {{top, 10.0}, {bottom, 2.0}};
    NaiveOffsetOptions o;
    o.normalSmoothingPasses = 0;
    const NaiveOffsetResult r = naiveOffsetReconstruction(skull, d, o);
    REQUIRE(r.mesh.vertexCount() == skull.vertexCount());
    for (std::size_t i = 0; i < skull.vertexCount(); ++i) {
        const Vec3& x = skull.positions[i];
        const double depth = r.mesh.positions[i].norm() - 50.0;
        const double w0 = 1.0 / (x - top).squaredNorm(), w1 = 1.0 / (x - bottom).squaredNorm();
        if ((x - top).norm() < 1e-9)
            CHECK(depth == Approx(10.0).margin(1e-3));
        else if ((x - bottom).norm() < 1e-9)
            CHECK(depth == Approx(2.0).margin(1e-3));
        else  // the angle-weighted normal of an icosphere vertex is radial to ~1e-3
            CHECK(depth == Approx((10.0 * w0 + 2.0 * w1) / (w0 + w1)).margin(2e-3));
    }
}

TEST_CASE("the inner surface of a hollow skull is dropped", "[forensic][naive]") {
    // A shell: the outer sphere faces out, the inner one (the endocranial wall) faces into the cavity.
    mesh::TriangleMesh shell = testing::icosphere(4, 50.0);
    const mesh::TriangleMesh inner = testing::icosphere(4, 44.0);
    const int base = static_cast<int>(shell.positions.size());
    for (const Vec3& p : inner.positions) shell.positions.push_back(p);
    for (const Vec3i& f : inner.faces) shell.faces.emplace_back(f[0] + base, f[2] + base, f[1] + base);
    REQUIRE(shell.signedVolume() > 0.0);
    const NaiveOffsetResult r = naiveOffsetReconstruction(shell, axisDowels(50.0, 4.0));
    CHECK(r.droppedVertices == inner.vertexCount());
    REQUIRE(r.mesh.vertexCount() == static_cast<std::size_t>(base));
    for (const Vec3& p : r.mesh.positions) CHECK(p.norm() == Approx(54.0).margin(1e-3));

    NaiveOffsetOptions all;
    all.outerSurfaceOnly = false;
    const NaiveOffsetResult kept = naiveOffsetReconstruction(shell, axisDowels(50.0, 4.0), all);
    CHECK(kept.mesh.vertexCount() == shell.vertexCount());  // the baseline's fault, kept on request
}

TEST_CASE("the naive offset refuses bad dowels", "[forensic][naive][errors]") {
    const mesh::TriangleMesh skull = testing::icosphere(2, 50.0);
    CHECK_THROWS_AS(naiveOffsetReconstruction(skull, {}), Error);
    const std::vector<OffsetDowel> negative = {{Vec3(0, 0, 50), -1.0}};
    CHECK_THROWS_AS(naiveOffsetReconstruction(skull, negative), Error);
    CHECK_THROWS_AS(naiveOffsetReconstruction(mesh::TriangleMesh{}, axisDowels(50, 3)), Error);
}

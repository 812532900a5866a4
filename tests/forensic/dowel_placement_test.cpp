// Standing dowels on a skull: snapping, stable normals, validation; on a sphere and on the real mean skull.
#include <cstdlib>
#include <filesystem>
#include <random>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "forensic/dowel_placement.h"
#include "mesh/mesh_reader.h"
#include "mesh/test_meshes.h"
#include "shared_data.h"

using namespace likeness;
using namespace likeness::forensic;

TEST_CASE("On a sphere, dowels snap to the surface and stand along the radius", "[dowels]") {
    const SkullModel skull(mesh::test::icosphere(5, 80.0));
    REQUIRE(skull.closed());
    DowelSet set;
    for (int i = 0; i < 20; ++i) {
        Dowel d;
        d.name = "d" + std::to_string(i);
        const Vec3 dir = Vec3(std::cos(i * 0.7), 0.3 * std::sin(i * 1.3), std::sin(i * 0.7)).normalized();
        d.position = (80.0 + (i % 5) - 2.0) * dir;  // up to 2 mm off the surface
        d.depthMm = 5.0;
        set.dowels.push_back(d);
    }
    const PlacementReport report = placeDowels(skull, set);
    CHECK(report.issues.empty());
    for (std::size_t i = 0; i < set.dowels.size(); ++i) {
        const Dowel& d = set.dowels[i];
        CHECK(d.position.norm() == Approx(80.0).margin(0.05));  // on the faceted sphere
        CHECK(d.direction.dot(d.position.normalized()) > std::cos(0.5 * M_PI / 180));
        CHECK(report.snapDistanceMm[i] <= 2.05);
    }
}

TEST_CASE("Validation reports dowels into the skull, through bone and tips inside; far dowels are errors", "[dowels]") {
    const SkullModel skull(mesh::test::icosphere(4, 80.0));
    DowelSet set;
    Dowel inward;
    inward.name = "inward";
    inward.position = Vec3(0, 0, 80);
    inward.direction = Vec3(0, 0, -1);
    inward.hasDirection = true;
    inward.depthMm = 10.0;
    Dowel through;  // tangent-ish, long enough to cross the sphere
    through.name = "through";
    through.position = Vec3(80, 0, 0);
    through.direction = Vec3(-1, 0, 0.2).normalized();
    through.hasDirection = true;
    through.depthMm = 200.0;
    set.dowels = {inward, through};
    const PlacementReport report = placeDowels(skull, set);
    std::string all;
    for (const PlacementIssue& issue : report.issues) all += issue.message + "\n";
    CHECK_THAT(all, Catch::Contains("inward: direction points into the skull"));
    CHECK_THAT(all, Catch::Contains("inward: the tip lies inside the skull"));
    CHECK_THAT(all, Catch::Contains("through: the dowel passes through bone"));

    DowelSet far;
    Dowel off;
    off.name = "nasion";
    off.position = Vec3(0, 0, 120);
    far.dowels = {off};
    PlacementOptions options;
    options.context = "case.json";
    CHECK_THROWS_WITH(placeDowels(skull, far, options),
                      Catch::Contains("case.json") && Catch::Contains("nasion") && Catch::Contains("misses the skull"));
}

TEST_CASE("Stable normals on the real mean skull: smooth where face normals are not, and outward", "[dowels][shared]") {
    const std::string path = likeness::testing::sharedDataFile("mean-skull-skin/skull.obj");
    const SkullModel skull(mesh::readMesh(path));
    // Points on the vault and the face: vertices in front of or above the centre, sampled at random.
    std::mt19937 rng(5);
    const auto& positions = skull.mesh().positions;
    std::uniform_int_distribution<std::size_t> pick(0, positions.size() - 1);
    const Vec3 centre = 0.5 * (skull.mesh().bounds().min + skull.mesh().bounds().max);
    int samples = 0, stableJumps = 0, faceJumps = 0, outward = 0, escaped = 0;
    while (samples < 300) {
        const Vec3 p = positions[pick(rng)];
        // Outer surface: the ray from the skull's centre through p leaves the skull at p.
        raycast::Ray out;
        out.origin = p + 0.05 * (p - centre).normalized();
        out.direction = (p - centre).normalized();
        if (skull.scene().intersect(out).hit) continue;
        ++samples;
        const Vec3 n = skull.stableNormal(p, 5.0);
        // Move 0.7 mm across the surface: the stable normal barely turns.
        const Vec3 q = skull.scene().closestPoint(p + 0.7 * n.unitOrthogonal()).point;
        const Vec3 m = skull.stableNormal(q, 5.0);
        if (n.dot(m) < std::cos(10 * M_PI / 180)) ++stableJumps;
        const raycast::ClosestPoint cp = skull.scene().closestPoint(p), cq = skull.scene().closestPoint(q);
        if (cp.normal.dot(cq.normal) < std::cos(10 * M_PI / 180)) ++faceJumps;
        if (n.dot((p - centre).normalized()) > 0) ++outward;
        raycast::Ray along;
        along.origin = p + 0.1 * n;
        along.direction = n;
        along.tFar = 30.0;
        if (!skull.scene().intersect(along).hit) ++escaped;
    }
    INFO("stable normal jumps " << stableJumps << ", face normal jumps " << faceJumps << ", outward " << outward
                                << ", escaped " << escaped << " of " << samples);
    // Measured: 22 stable jumps against 98 face-normal jumps, 291 outward, 278 escaping (of 300); the
    // jumps and the rest sit at sharp rims, teeth and the orbits, where a 0.7 mm step crosses a crest.
    CHECK(stableJumps <= samples / 10);
    CHECK(faceJumps > 3 * stableJumps);
    CHECK(outward >= samples * 95 / 100);
    CHECK(escaped >= samples * 90 / 100);
}

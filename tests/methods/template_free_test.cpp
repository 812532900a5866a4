// The template-free method (seed 000, section IV) on spheres, where the true skin is known: constant depth
// gives the sphere of radius r + d; d_max rejects the points over a planted hole, which the fill closes;
// the area and distance weights reproduce the landmarks' own depths.
#include <catch2/catch.hpp>

#include "forensic/landmark_network.h"
#include "mesh/mesh_topology.h"
#include "mesh/test_meshes.h"
#include "methods/template_free.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;

namespace {

constexpr double kRadius = 80.0;

// Landmarks on a 5 x 5 grid over the front of the sphere, standing radially, with the automatic
// network over them named as a reference network.
struct SphereCase {
    std::vector<Dowel> dowels;
    ReferenceNetwork network;
};

SphereCase sphereCase() {
    SphereCase c;
    std::vector<Vec3> points;
    for (int a = -2; a <= 2; ++a)
        for (int h = -2; h <= 2; ++h) {
            Dowel d;
            d.name = "p" + std::to_string(c.dowels.size());
            const double theta = a * 0.3, phi = h * 0.3;
            d.position =
                kRadius * Vec3(std::sin(theta) * std::cos(phi), std::sin(phi), std::cos(theta) * std::cos(phi));
            d.direction = d.position.normalized();
            d.hasDirection = true;
            c.dowels.push_back(d);
            points.push_back(d.position);
        }
    for (const auto& t : landmarkNetwork(points))
        c.network.triangles.push_back({c.dowels[t[0]].name, c.dowels[t[1]].name, c.dowels[t[2]].name});
    c.network.file = "sphere network";
    return c;
}

double maxRadiusError(const mesh::TriangleMesh& m, double radius) {
    double worst = 0;
    for (const Vec3& p : m.positions) worst = std::max(worst, std::abs(p.norm() - radius));
    return worst;
}

}  // namespace

TEST_CASE("Template-free on a sphere with constant depth: every skin point at radius r + d", "[template-free]") {
    const SkullModel skull(mesh::test::icosphere(6, kRadius));
    const SphereCase c = sphereCase();
    REQUIRE(c.network.triangles.size() == 32);
    TemplateFreeOptions options;
    options.levelOfDetail = 8;
    const TemplateFreeReconstructor recon(skull, c.dowels, c.network, options);
    const TemplateFreeReport& r = recon.report();
    // Eq. 1: sum_{i=1}^{LOD-2} i interior points per triangle; LOD - 1 on each of the 56 edges.
    CHECK(r.interiorPoints == 32 * (6 * 7 / 2));
    CHECK(r.edgePoints == 56 * 7);
    CHECK(r.landmarks == 25);
    CHECK(r.rejected == 0);
    CHECK(r.projected == r.interiorPoints + r.edgePoints);
    CHECK(r.holes == 0);
    CHECK_FALSE(r.flippedNetwork);
    const TemplateFreeVariant v = recon.reconstruct(std::vector<double>(c.dowels.size(), 6.0));
    CHECK(static_cast<int>(v.mesh.vertexCount()) == r.landmarks + r.edgePoints + r.interiorPoints);
    CHECK(v.mesh.faceCount() == 32u * 64u);
    // The error is the icosphere's facets lying inside radius 80 and the blended normals' slight tilt.
    CHECK(maxRadiusError(v.mesh, kRadius + 6.0) < 0.008);  // measured 0.0055 mm
    // One consistently oriented surface, outward: shared edges share vertices.
    const mesh::EdgeCounts edges = mesh::countEdges(v.mesh);
    CHECK(edges.nonManifoldEdges == 0);
    CHECK(edges.inconsistentEdges == 0);
    CHECK(edges.boundaryEdges == 16u * 8u);
    for (std::size_t i = 0; i < v.mesh.vertexCount(); ++i)
        CHECK(v.mesh.normals[i].dot(v.mesh.positions[i].normalized()) > 0.99);
}

TEST_CASE("Template-free weights: landmark depths reproduced, edges blend their two ends", "[template-free]") {
    const Vec3 p1(0, 0, 0), p2(30, 0, 0), p3(5, 20, 0);
    for (const auto& [p, expect] : std::vector<std::pair<Vec3, std::array<double, 3>>>{
             {p1, {1, 0, 0}}, {p2, {0, 1, 0}}, {p3, {0, 0, 1}}, {(p1 + p2 + p3) / 3.0, {1 / 3.0, 1 / 3.0, 1 / 3.0}}}) {
        // Off the plane along its normal: the same weights (eq. 6–8 measure areas in the plane).
        const auto w = areaWeights(p + Vec3(0, 0, 4.0), p1, p2, p3);
        for (int k = 0; k < 3; ++k) CHECK(w[k] == Approx(expect[k]).margin(1e-12));
    }
    const auto e = distanceWeights(Vec3(7.5, 3.0, -2.0), p1, p2);
    CHECK(e[0] == Approx(0.75));
    CHECK(e[1] == Approx(0.25));
    CHECK(distanceWeights(p2, p1, p2)[1] == Approx(1.0));

    const SkullModel skull(mesh::test::icosphere(5, kRadius));
    const SphereCase c = sphereCase();
    const TemplateFreeReconstructor recon(skull, c.dowels, c.network, {});
    std::vector<double> depths;
    for (std::size_t i = 0; i < c.dowels.size(); ++i) depths.push_back(3.0 + 0.5 * static_cast<double>(i));
    const TemplateFreeVariant v = recon.reconstruct(depths);
    const auto& points = recon.points();
    REQUIRE(points.size() == v.mesh.vertexCount());
    int landmarks = 0, edges = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto& p = points[i];
        REQUIRE(p.accepted);
        // The weights at the projected point are its place in the subdivision.
        Vec3 blend = Vec3::Zero();
        for (int k = 0; k < 3; ++k) blend += p.weights[k] * c.dowels[p.from[k]].position;
        CHECK((blend - p.reference).norm() < 1e-9);
        double depth = 0, lo = 1e9, hi = -1e9;
        for (int k = 0; k < 3; ++k) {
            depth += p.weights[k] * depths[p.from[k]];
            if (p.weights[k] > 1e-12) {
                lo = std::min(lo, depths[p.from[k]]);
                hi = std::max(hi, depths[p.from[k]]);
            }
        }
        CHECK(depth >= lo - 1e-9);
        CHECK(depth <= hi + 1e-9);
        CHECK((v.mesh.positions[i] - p.skull).norm() == Approx(depth).margin(1e-9));
        if (p.weights[0] == 1.0) {
            // A landmark: its own depth along its own dowel (eq. 4 with u = 1).
            ++landmarks;
            CHECK((v.mesh.positions[i] - v.tips[p.from[0]]).norm() < 1e-12);
        } else if (p.weights[2] == 0.0) {
            ++edges;  // eq. 9–12: two landmarks only
            CHECK(p.weights[0] + p.weights[1] == Approx(1.0));
        }
    }
    CHECK(landmarks == 25);
    CHECK(edges == recon.report().edgePoints);
}

TEST_CASE("Template-free: d_max rejects the points over a hole in the skull; the fill closes it", "[template-free]") {
    // Punch a hole of 6 mm radius in the sphere under the centroid of the network triangle nearest the pole
    // (its inradius is 7 mm).
    mesh::TriangleMesh sphere = mesh::test::icosphere(5, kRadius);
    const SphereCase c = sphereCase();
    Vec3 centre = Vec3::Zero();
    for (const auto& t : c.network.triangles) {
        Vec3 centroid = Vec3::Zero();
        for (const std::string& n : t)
            for (const Dowel& d : c.dowels)
                if (d.name == n) centroid += d.position / 3.0;
        centroid = kRadius * centroid.normalized();
        if (centre.isZero() || centroid.z() > centre.z()) centre = centroid;
    }
    auto inHole = [&](const Vec3& p) { return (p.normalized() * kRadius - centre).norm() < 6.0; };  // p on the sphere
    std::erase_if(sphere.faces, [&](const Eigen::Vector3i& f) {
        return inHole((sphere.positions[f[0]] + sphere.positions[f[1]] + sphere.positions[f[2]]) / 3.0);
    });
    const SkullModel skull(sphere);
    const std::vector<double> depths(c.dowels.size(), 5.0);

    TemplateFreeOptions options;
    options.maxProjectionMm = 10.0;
    const TemplateFreeReconstructor recon(skull, c.dowels, c.network, options);
    const TemplateFreeReport& r = recon.report();
    REQUIRE(r.rejected > 0);
    CHECK(r.holes == 1);
    CHECK(r.filled == r.rejected);
    int overHole = 0;
    for (const auto& p : recon.points()) {
        // Rejected exactly where the ray goes through the hole (margins for the hole's ragged edge and the
        // rays running along the triangle normals rather than radially).
        const double fromCentre = (p.reference.normalized() * kRadius - centre).norm();
        if (!p.accepted) CHECK(fromCentre < 7.5);
        if (fromCentre < 4.5) {
            CHECK_FALSE(p.accepted);
            ++overHole;
        }
    }
    CHECK(overHole > 0);
    const TemplateFreeVariant filled = recon.reconstruct(depths);
    CHECK(filled.mesh.vertexCount() == recon.points().size());
    CHECK(mesh::boundaryLoops(filled.mesh).size() == 1);  // the network's own rim only
    // The fill follows the sphere r + d over the hole (the bi-Laplacian fill of the skull distance): measured
    // 0.017 mm over the hole, 0.023 mm elsewhere. (A hole across a network edge fills less well, 0.76 mm for
    // a 12 mm hole here: the smooth fill cannot follow the network's crease.)
    CHECK(maxRadiusError(filled.mesh, kRadius + 5.0) < 0.05);

    // Without the fill the hole stays open: faces over it are gone and a second boundary loop appears.
    options.fillHoles = false;
    const TemplateFreeReconstructor open(skull, c.dowels, c.network, options);
    const TemplateFreeVariant holed = open.reconstruct(depths);
    CHECK(open.report().filled == 0);
    CHECK(holed.mesh.vertexCount() == recon.points().size() - static_cast<std::size_t>(r.rejected));
    CHECK(mesh::boundaryLoops(holed.mesh).size() == 2);
    CHECK(maxRadiusError(holed.mesh, kRadius + 5.0) < 0.05);

    // A d_max beyond the sphere's diameter lets the rays reach the far wall: the rule is what rejects.
    options.maxProjectionMm = 200.0;
    const TemplateFreeReconstructor far(skull, c.dowels, c.network, options);
    CHECK(far.report().rejected < r.rejected);
}

TEST_CASE("Template-free: a mirrored skull turns the network round; missing landmarks drop triangles",
          "[template-free]") {
    const SkullModel skull(mesh::test::icosphere(4, kRadius));
    SphereCase c = sphereCase();
    for (auto& t : c.network.triangles) std::swap(t[1], t[2]);  // as a left/right mirror would make it
    TemplateFreeOptions options;
    options.levelOfDetail = 4;
    const TemplateFreeReconstructor recon(skull, c.dowels, c.network, options);
    CHECK(recon.report().flippedNetwork);
    const TemplateFreeVariant v = recon.reconstruct(std::vector<double>(c.dowels.size(), 4.0));
    for (std::size_t i = 0; i < v.mesh.vertexCount(); ++i)
        CHECK(v.mesh.normals[i].dot(v.mesh.positions[i].normalized()) > 0.9);

    std::vector<Dowel> fewer(c.dowels.begin() + 1, c.dowels.end());
    const TemplateFreeReconstructor partial(skull, fewer, c.network, options);
    CHECK(!partial.report().droppedTriangles.empty());
    CHECK(partial.report().networkTriangles + static_cast<int>(partial.report().droppedTriangles.size()) == 32);
    CHECK(partial.report().missingLandmarks == std::vector<std::string>{c.dowels.front().name});
    CHECK_THAT(partial.setupSummary(), Catch::Contains("left out: the network triangles at " + c.dowels.front().name));
    CHECK_THROWS_WITH(TemplateFreeReconstructor(skull, {}, c.network, options), Catch::Contains("sphere network"));
}

TEST_CASE("Template-free: maxOutwardMm accepts bone outside the network beyond d_max, not bone behind it",
          "[template-free]") {
    // The network's chords sag up to ~1.8 mm under the sphere: d_max 1 mm rejects the deepest points.
    const SkullModel skull(mesh::test::icosphere(5, kRadius));
    const SphereCase c = sphereCase();
    TemplateFreeOptions options;
    options.maxProjectionMm = 1.0;
    const TemplateFreeReconstructor strict(skull, c.dowels, c.network, options);
    REQUIRE(strict.report().rejected > 0);
    options.maxOutwardMm = 5.0;
    const TemplateFreeReconstructor outward(skull, c.dowels, c.network, options);
    CHECK(outward.report().rejected == 0);
    CHECK(outward.report().maxAcceptedMm > 1.0);
    // A sphere inside the network (every chord point outside the bone) gains nothing from it.
    const SkullModel small(mesh::test::icosphere(5, kRadius - 3.0));
    CHECK(TemplateFreeReconstructor(small, c.dowels, c.network, options).report().projected == 0);
}

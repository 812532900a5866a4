// Extra dowels (seed 000 IV.A–C): on the skull, blended depths, none over missing bone.
#include <catch2/catch.hpp>

#include "forensic/dowel_placement.h"
#include "forensic/landmark_network.h"
#include "mesh/test_meshes.h"
#include "methods/extra_dowels.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;

namespace {

// Dowels on a grid over the front of a sphere of radius 80 (the "skull"), standing radially.
std::vector<Dowel> gridDowels() {
    std::vector<Dowel> dowels;
    for (int a = -2; a <= 2; ++a)
        for (int h = -2; h <= 2; ++h) {
            Dowel d;
            const double theta = a * 0.3, phi = h * 0.3;
            d.position = 80.0 * Vec3(std::sin(theta) * std::cos(phi), std::sin(phi), std::cos(theta) * std::cos(phi));
            d.direction = d.position.normalized();
            d.hasDirection = true;
            dowels.push_back(d);
        }
    return dowels;
}

}  // namespace

TEST_CASE("Extra dowels lie on the skull, between their corners, with blended depths", "[extra]") {
    const SkullModel skull(mesh::test::icosphere(5, 80.0));
    const std::vector<Dowel> dowels = gridDowels();
    std::vector<Vec3> points;
    for (const Dowel& d : dowels) points.push_back(d.position);
    const auto network = landmarkNetwork(points);
    REQUIRE(network.size() == 32);
    ExtraDowelOptions options;
    options.segments = 4;
    ExtraDowelReport report;
    const std::vector<ExtraDowel> extras = generateExtraDowels(skull, dowels, network, options, &report);
    // 3 interior points per triangle, 3 per edge: 32*3 + 56*3.
    CHECK(report.candidates == 32 * 3 + 56 * 3);
    CHECK(static_cast<int>(extras.size()) == report.candidates);
    std::vector<double> depths;
    for (std::size_t i = 0; i < dowels.size(); ++i) depths.push_back(4.0 + 0.1 * static_cast<double>(i));
    for (const ExtraDowel& x : extras) {
        CHECK(x.dowel.position.norm() == Approx(80.0).margin(0.1));
        CHECK(x.dowel.direction.dot(x.dowel.position.normalized()) > 0.999);
        CHECK(x.weights[0] + x.weights[1] + x.weights[2] == Approx(1.0));
        double lo = 1e9, hi = -1e9;
        for (int k = 0; k < 3; ++k)
            if (x.weights[k] > 0) {
                lo = std::min(lo, depths[x.from[k]]);
                hi = std::max(hi, depths[x.from[k]]);
            }
        const double depth = blendedDepth(x, depths);
        CHECK(depth >= lo - 1e-12);
        CHECK(depth <= hi + 1e-12);
        CHECK(x.dowel.set == "extra");
    }
}

TEST_CASE("No extra dowel stands over missing bone", "[extra]") {
    mesh::TriangleMesh sphere = mesh::test::icosphere(5, 80.0);
    // Cut a hole of radius ~20 mm around the front (+Z).
    std::vector<Eigen::Vector3i> kept;
    for (const auto& f : sphere.faces) {
        const Vec3 c = (sphere.positions[f[0]] + sphere.positions[f[1]] + sphere.positions[f[2]]) / 3.0;
        if (!(c.z() > 0 && std::hypot(c.x(), c.y()) < 20.0)) kept.push_back(f);
    }
    sphere.faces = kept;
    const SkullModel skull(sphere);
    std::vector<Dowel> dowels = gridDowels();
    std::erase_if(dowels, [](const Dowel& d) { return std::hypot(d.position.x(), d.position.y()) < 20.0; });
    std::vector<Vec3> points;
    for (const Dowel& d : dowels) points.push_back(d.position);
    LandmarkNetworkOptions wide;
    wide.maxEdgeMm = 100.0;  // let triangles span the hole
    const auto network = landmarkNetwork(points, wide);
    ExtraDowelReport report;
    const std::vector<ExtraDowel> extras = generateExtraDowels(skull, dowels, network, {}, &report);
    CHECK(report.droppedNoBone > 0);
    for (const ExtraDowel& x : extras) {
        CHECK(std::hypot(x.dowel.position.x(), x.dowel.position.y()) >= 19.0);
        CHECK(x.dowel.position.norm() == Approx(80.0).margin(0.1));
    }
}

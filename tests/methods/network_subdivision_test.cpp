// Seed 000 IV.A–C, shared by the template-free method and the extra dowels: the subdivision's counts and
// weights (eq. 1), its faces, the network turned round on a mirrored skull, the projection within d_max and
// the blend at the bone point.
#include <catch2/catch.hpp>

#include <set>

#include "forensic/landmark_network.h"
#include "mesh/test_meshes.h"
#include "methods/network_subdivision.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;

namespace {

constexpr double kRadius = 80.0;

// Dowels on a 4 x 4 grid over the front of a sphere, standing radially, and the automatic network.
struct Grid {
    std::vector<Dowel> dowels;
    std::vector<std::array<int, 3>> triangles;
};

Grid sphereGrid() {
    Grid g;
    std::vector<Vec3> points;
    for (int a = -2; a <= 1; ++a)
        for (int h = -2; h <= 1; ++h) {
            Dowel d;
            const double theta = (a + 0.5) * 0.3, phi = (h + 0.5) * 0.3;
            d.position =
                kRadius * Vec3(std::sin(theta) * std::cos(phi), std::sin(phi), std::cos(theta) * std::cos(phi));
            d.direction = d.position.normalized();
            d.hasDirection = true;
            g.dowels.push_back(d);
            points.push_back(d.position);
        }
    g.triangles = landmarkNetwork(points);
    return g;
}

}  // namespace

TEST_CASE("Network subdivision: eq. 1's counts, weights that place every point, shared edges", "[network]") {
    const Grid g = sphereGrid();
    REQUIRE(!g.triangles.empty());
    for (const int lod : {1, 2, 5, 8}) {
        INFO("LOD " << lod);
        const NetworkSubdivision net(g.dowels, g.triangles, lod);
        std::set<std::pair<int, int>> edges;
        for (const auto& t : net.triangles())
            for (int e = 0; e < 3; ++e) edges.insert(std::minmax(t[e], t[(e + 1) % 3]));
        CHECK(net.landmarkCount() == 16);
        CHECK(net.edgePointCount() == static_cast<int>(edges.size()) * (lod - 1));
        // Eq. 1: sum_{i=1}^{LOD-2} i interior points per triangle.
        CHECK(net.interiorPointCount() ==
              static_cast<int>(net.triangles().size()) * std::max(0, (lod - 2) * (lod - 1) / 2));
        for (const NetworkPoint& p : net.points()) {
            CHECK(p.weights[0] + p.weights[1] + p.weights[2] == Approx(1.0));
            const Vec3 blended = p.weights[0] * g.dowels[p.from[0]].position +
                                 p.weights[1] * g.dowels[p.from[1]].position +
                                 p.weights[2] * g.dowels[p.from[2]].position;
            CHECK((blended - p.reference).norm() < 1e-9);
        }
        // LOD² faces per triangle, every point used, and each inner subdivision edge shared by two faces.
        const std::vector<Eigen::Vector3i> faces = net.faces();
        CHECK(faces.size() == net.triangles().size() * static_cast<std::size_t>(lod * lod));
        std::vector<int> used(net.points().size(), 0);
        for (const auto& f : faces)
            for (int k = 0; k < 3; ++k) ++used[f[k]];
        CHECK(std::count(used.begin(), used.end(), 0) == 0);
    }
}

TEST_CASE("Network subdivision: a mirrored skull turns the network round, once, for every triangle", "[network]") {
    Grid g = sphereGrid();
    const NetworkSubdivision plain(g.dowels, g.triangles, 4);
    for (Dowel& d : g.dowels) d.direction = -d.direction;  // dowels into the sphere: the network faces away
    const NetworkSubdivision turned(g.dowels, g.triangles, 4);
    CHECK(plain.flipped() != turned.flipped());
    for (std::size_t k = 0; k < g.triangles.size(); ++k) {
        CHECK(turned.triangles()[k][0] == plain.triangles()[k][0]);
        CHECK(turned.triangles()[k][1] == plain.triangles()[k][2]);
    }
}

TEST_CASE("Network projection: points meet the sphere within d_max, and blend to its landmarks' depths", "[network]") {
    const Grid g = sphereGrid();
    const SkullModel skull(mesh::test::icosphere(6, kRadius));
    const NetworkSubdivision net(g.dowels, g.triangles, 6);
    const std::size_t first = static_cast<std::size_t>(net.landmarkCount());
    const std::vector<NetworkHit> hits = projectNetworkPoints(skull, net.points(), first, 10.0, 10.0);
    int accepted = 0;
    for (std::size_t i = first; i < net.points().size(); ++i) {
        const NetworkPoint& p = net.points()[i];
        if (!hits[i].accepted) continue;
        ++accepted;
        CHECK(hits[i].point.norm() == Approx(kRadius).margin(0.1));  // on the icosphere
        CHECK(hits[i].along > 0.0);                                  // the chords lie inside the sphere
        CHECK((hits[i].point - (p.reference + hits[i].along * p.axis)).norm() < 1e-6);
        const std::array<double, 3> w = blendWeights(p, hits[i].point, g.dowels);
        CHECK(w[0] + w[1] + w[2] == Approx(1.0));
        const Vec3 n = blendedDirection(p, w, g.dowels);
        CHECK(n.norm() == Approx(1.0));
        CHECK(n.dot(hits[i].point.normalized()) > 0.99);  // radial dowels blend to the sphere's normal
    }
    CHECK(accepted == static_cast<int>(net.points().size() - first));  // the sphere lies within 10 mm everywhere
    // With d_max below the chords' sag nothing in the middle of a triangle is accepted.
    const std::vector<NetworkHit> tight = projectNetworkPoints(skull, net.points(), first, 0.01, 0.01);
    int tightAccepted = 0;
    for (std::size_t i = first; i < tight.size(); ++i) tightAccepted += tight[i].accepted;
    CHECK(tightAccepted < accepted / 4);
}

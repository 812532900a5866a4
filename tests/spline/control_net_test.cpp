// Control nets as drawn: every point where the surface keeps it, edges only between grid neighbours.
#include <catch2/catch.hpp>

#include <set>

#include "spline/control_net.h"
#include "spline/test_surfaces.h"

using namespace likeness;
using namespace likeness::spline;

namespace {

// Whether logical indices a and b are neighbours on `d` along u (with the periodic wrap) or along v.
bool neighbours(const SurfaceDomain& d, std::array<int, 2> a, std::array<int, 2> b) {
    const int du = d.periodicU ? (((b[0] - a[0]) % d.cellsU) + d.cellsU) % d.cellsU : b[0] - a[0];
    const int dv = b[1] - a[1];
    return (dv == 0 && (du == 1 || (d.periodicU && du == d.cellsU - 1))) || (dv == 1 && (du == 0 || b[1] == d.cellsV));
}

}  // namespace

TEST_CASE("Level 0 of the generic head: every control point once, the pole once, a grid of edges", "[control_net]") {
    const HierarchicalSurface head = makeGenericHead();
    const SurfaceDomain& d = head.domain(0);
    const ControlNet net = controlNet(head, 0);
    // Rows -1 .. cellsV - 1 of cellsU points each, plus the pole (row cellsV).
    REQUIRE(net.points.size() == static_cast<std::size_t>(d.cellsU * (d.cellsV + 1) + 1));
    REQUIRE(net.logical.size() == net.points.size());
    for (std::size_t k = 0; k < net.points.size(); ++k)
        CHECK((net.points[k] - head.controlPoint(0, net.logical[k][0], net.logical[k][1])).norm() < 1e-12);
    // Around: cellsU per row (cellsV + 1 rows); along v: cellsU per pair of rows (cellsV pairs) and from the
    // top ring to the pole.
    CHECK(net.edges.size() == static_cast<std::size_t>(2 * d.cellsU * (d.cellsV + 1)));
    std::set<std::array<int, 2>> seen;
    for (const auto& e : net.edges) {
        CHECK(neighbours(d, net.logical[e[0]], net.logical[e[1]]));
        CHECK(seen.insert({std::min(e[0], e[1]), std::max(e[0], e[1])}).second);
    }
}

TEST_CASE("A refined patch shows only its active points, joined to active neighbours", "[control_net]") {
    HierarchicalSurface head = makeGenericHead();
    std::vector<std::array<int, 2>> cells;
    for (int cu = 4; cu < 8; ++cu)
        for (int cv = 4; cv < 7; ++cv) cells.push_back({cu, cv});
    head.refine(0, cells);
    const ControlNet net = controlNet(head, 1);
    const auto active = head.activeControlPoints(1);
    REQUIRE(net.points.size() == active.size());
    REQUIRE(net.points.size() < head.domain(1).size() / 4);
    REQUIRE(!net.edges.empty());
    for (std::size_t k = 0; k < net.points.size(); ++k) {
        CHECK(head.isActive(1, net.logical[k][0], net.logical[k][1]));
        CHECK((net.points[k] - head.controlPoint(1, net.logical[k][0], net.logical[k][1])).norm() < 1e-12);
    }
    for (const auto& e : net.edges) CHECK(neighbours(head.domain(1), net.logical[e[0]], net.logical[e[1]]));
}

TEST_CASE("An open patch has (cells + 3)^2 points and 2 (cells + 3)(cells + 2) edges", "[control_net]") {
    const HierarchicalSurface patch(testing::openPatch(4));
    const ControlNet net = controlNet(patch, 0);
    CHECK(net.points.size() == 49);
    CHECK(net.edges.size() == 2 * 7 * 6);
}

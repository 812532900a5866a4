#include <catch2/catch.hpp>

#include "mesh/mesh_topology.h"
#include "spline/tessellate.h"
#include "test_surfaces.h"

using namespace likeness;
using namespace likeness::spline;

TEST_CASE("the head tessellation is watertight at the crown, open only at the neck", "[spline][tessellate][crown]") {
    const HierarchicalSurface h = likeness::testing::detailedHead();
    for (int n : {16, 37, 128}) {
        const mesh::TriangleMesh m = tessellate(h, {n, n, true});
        CHECK(m.vertexCount() == static_cast<std::size_t>(n * n + 1));
        CHECK(m.faceCount() == static_cast<std::size_t>(2 * n * (n - 1) + n));
        const mesh::EdgeCounts e = mesh::countEdges(m);
        CHECK(e.nonManifoldEdges == 0);
        CHECK(e.inconsistentEdges == 0);
        CHECK(e.boundaryEdges == static_cast<std::size_t>(n));  // the neck ring only
        const auto loops = mesh::boundaryLoops(m);
        REQUIRE(loops.size() == 1);
        for (int v : loops[0]) CHECK(m.uvs[v].y() == 0.0);
        // Oriented outward: the volume closed by capping the neck is positive.
        CHECK(m.signedVolume() > 0.0);
    }
}

TEST_CASE("tessellation carries (u,v) and unit normals per vertex", "[spline][tessellate]") {
    const HierarchicalSurface h = likeness::testing::detailedHead();
    const mesh::TriangleMesh m = tessellate(h, {24, 20, true});
    REQUIRE(m.uvs.size() == m.vertexCount());
    REQUIRE(m.normals.size() == m.vertexCount());
    for (std::size_t i = 0; i < m.vertexCount(); i += 7) {
        CHECK((h.evaluate(m.uvs[i].x(), m.uvs[i].y()).position - m.positions[i]).norm() <= 1e-9);
        CHECK(m.normals[i].norm() == Approx(1.0));
    }
}

TEST_CASE("an open patch tessellates to a grid with (n+1)^2 vertices", "[spline][tessellate]") {
    const TensorSurface t = likeness::testing::openPatch(4);
    const mesh::TriangleMesh m = tessellate(t, {10, 8, false});
    CHECK(m.vertexCount() == 11u * 9u);
    CHECK(m.faceCount() == 2u * 10u * 8u);
    CHECK(mesh::countEdges(m).boundaryEdges == 2u * (10u + 8u));
}

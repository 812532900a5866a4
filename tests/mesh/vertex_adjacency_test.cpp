// Vertex adjacency: the one-rings of a tetrahedron and an open fan, and boundary flags.
#include <catch2/catch.hpp>

#include "mesh/vertex_adjacency.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

TEST_CASE("vertexAdjacency of a tetrahedron: every vertex sees the other three, no boundary", "[adjacency]") {
    const VertexAdjacency adj = vertexAdjacency(test::tetra());
    REQUIRE(adj.offsets.size() == 5);
    CHECK(adj.neighbours.size() == 12);
    for (int v = 0; v < 4; ++v) {
        std::vector<int> expected;
        for (int w = 0; w < 4; ++w)
            if (w != v) expected.push_back(w);
        const auto ring = adj.of(v);
        CHECK(std::vector<int>(ring.begin(), ring.end()) == expected);
        CHECK(adj.boundary[v] == 0);
    }
}

TEST_CASE("vertexAdjacency of an open fan marks every vertex on its rim; skips degenerate edges", "[adjacency]") {
    TriangleMesh fan;
    fan.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(5, 5, 5)};
    fan.faces = {{0, 1, 2}, {0, 2, 3}, {4, 4, 1}};
    const VertexAdjacency adj = vertexAdjacency(fan);
    const auto ring0 = adj.of(0);
    CHECK(std::vector<int>(ring0.begin(), ring0.end()) == std::vector<int>{1, 2, 3});
    const auto ring2 = adj.of(2);
    CHECK(std::vector<int>(ring2.begin(), ring2.end()) == std::vector<int>{0, 1, 3});
    const auto ring4 = adj.of(4);
    CHECK(std::vector<int>(ring4.begin(), ring4.end()) == std::vector<int>{1});
    CHECK(adj.boundary[0] == 1);  // edges 0-1 and 0-3 have one face each
    CHECK(adj.boundary[1] == 1);
    CHECK(adj.boundary[2] == 1);  // edges 1-2 and 2-3 are on the rim
}

TEST_CASE("vertexFaces lists each face once around each of its vertices", "[adjacency]") {
    TriangleMesh m = test::tetra();
    m.faces.push_back({0, 0, 1});  // a degenerate face repeating vertex 0
    const VertexFaces vf = vertexFaces(m);
    const auto around0 = vf.of(0);
    CHECK(std::vector<int>(around0.begin(), around0.end()) == std::vector<int>{0, 1, 2, 4});
    const auto around3 = vf.of(3);
    CHECK(std::vector<int>(around3.begin(), around3.end()) == std::vector<int>{1, 2, 3});
    CHECK(vf.faces.size() == 14);
}

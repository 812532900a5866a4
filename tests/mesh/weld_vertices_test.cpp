#include <catch2/catch.hpp>

#include "mesh/mesh_topology.h"
#include "mesh/remove_degenerate_faces.h"
#include "mesh/remove_duplicate_faces.h"
#include "mesh/weld_vertices.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

// `mesh` as a triangle soup: three own vertices per face, each nudged by up to `jitter` mm.
TriangleMesh soup(const TriangleMesh& mesh, double jitter) {
    TriangleMesh s;
    int i = 0;
    for (const auto& f : mesh.faces) {
        for (int k = 0; k < 3; ++k)
            s.positions.push_back(mesh.positions[f[k]] + Vec3::Constant(jitter * ((i * 7) % 3 - 1)));
        s.faces.emplace_back(i * 3, i * 3 + 1, i * 3 + 2);
        ++i;
    }
    return s;
}

}  // namespace

TEST_CASE("weldVertices: exact and with tolerance restore a closed sphere", "[mesh][weld]") {
    const TriangleMesh sphere = test::icosphere(2, 50.0);
    TriangleMesh exact = soup(sphere, 0.0);
    const std::size_t before = exact.vertexCount();
    CHECK(weldVertices(exact) == before - sphere.vertexCount());
    CHECK(exact.vertexCount() == sphere.vertexCount());
    CHECK(countEdges(exact).boundaryEdges == 0);

    TriangleMesh jittered = soup(sphere, 1e-4);
    TriangleMesh untouched = jittered;
    CHECK(weldVertices(untouched, 0.0) < jittered.vertexCount() - sphere.vertexCount());
    weldVertices(jittered, 1e-3);
    CHECK(jittered.vertexCount() == sphere.vertexCount());
    CHECK(countEdges(jittered).boundaryEdges == 0);
}

TEST_CASE("removeDegenerateFaces and removeDuplicateFaces", "[mesh][cleanup]") {
    TriangleMesh m = test::tetra();
    m.positions.push_back(Vec3(2, 0, 0));  // collinear with 0 and 1
    m.faces.push_back({0, 1, 4});          // zero area
    m.faces.push_back({2, 2, 3});          // repeated index
    m.faces.push_back({1, 3, 2});          // reversed duplicate of {1,2,3}
    m.faces.push_back({2, 3, 1});          // rotated duplicate of {1,2,3}
    CHECK(removeDegenerateFaces(m) == 2);
    CHECK(removeDuplicateFaces(m) == 2);
    CHECK(m.faceCount() == 4);
    CHECK(countEdges(m).boundaryEdges == 0);
}

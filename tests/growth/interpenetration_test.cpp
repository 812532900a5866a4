// Interpenetration: none on clean meshes; planted crossings found and equal to a brute-force pair test;
// crossed vertices; prevention by sub-stepping.
#include <set>

#include <catch2/catch.hpp>

#include "growth/interpenetration.h"
#include "growth_fixtures.h"
#include "raycast/triangle_queries.h"

using namespace likeness;
using namespace likeness::growth;

namespace {

mesh::TriangleMesh concatenate(const mesh::TriangleMesh& a, const mesh::TriangleMesh& b) {
    mesh::TriangleMesh m = a;
    const int offset = static_cast<int>(a.vertexCount());
    m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
    for (const Vec3i& f : b.faces) m.faces.emplace_back(f[0] + offset, f[1] + offset, f[2] + offset);
    return m;
}

// Whether an edge of one triangle crosses the other (both ways): the brute-force reference.
bool trianglesCross(const mesh::TriangleMesh& m, int f, int g) {
    const auto edgeCrosses = [&](int a, int b) {
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = m.positions[static_cast<std::size_t>(m.faces[a][k])];
            const Vec3& q = m.positions[static_cast<std::size_t>(m.faces[a][(k + 1) % 3])];
            const Vec3i& t = m.faces[static_cast<std::size_t>(b)];
            const auto hit =
                raycast::intersectTriangle(p, q - p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], true);
            if (hit && hit->t > 0.0 && hit->t < 1.0) return true;
        }
        return false;
    };
    return edgeCrosses(f, g) || edgeCrosses(g, f);
}

}  // namespace

TEST_CASE("a clean sphere has no self-intersections and growing it outwards crosses nothing",
          "[growth][interpenetration]") {
    const mesh::TriangleMesh m = test::sphere(4, 50.0);
    CHECK(selfIntersections(m).empty());
    mesh::TriangleMesh grown = m;
    for (Vec3& p : grown.positions) p *= 1.1;
    const InterpenetrationReport r = checkInterpenetration(m, grown);
    CHECK(r.clean());
}

TEST_CASE("two overlapping spheres: the crossing face pairs equal a brute-force test", "[growth][interpenetration]") {
    mesh::TriangleMesh b = test::sphere(2, 10.0);
    for (Vec3& p : b.positions) p += Vec3(13.1, 2.3, -1.7);
    const mesh::TriangleMesh m = concatenate(test::sphere(2, 10.0), b);
    const auto pairs = selfIntersections(m);
    std::set<std::pair<int, int>> brute;
    for (int f = 0; f < static_cast<int>(m.faceCount()); ++f)
        for (int g = f + 1; g < static_cast<int>(m.faceCount()); ++g) {
            bool share = false;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) share |= m.faces[f][i] == m.faces[g][j];
            if (!share && trianglesCross(m, f, g)) brute.emplace(f, g);
        }
    CHECK(brute.size() > 10);
    CHECK(std::set<std::pair<int, int>>(pairs.begin(), pairs.end()) == brute);
}

TEST_CASE("a vertex pushed through the far side of a sphere is found crossing, its faces intersecting",
          "[growth][interpenetration]") {
    const mesh::TriangleMesh m = test::sphere(3, 30.0);
    mesh::TriangleMesh grown = m;
    grown.positions[0] = -1.3 * m.positions[0];  // through the centre and out of the opposite side
    const InterpenetrationReport r = checkInterpenetration(m, grown);
    CHECK(r.crossedVertices == std::vector<int>{0});
    REQUIRE_FALSE(r.facePairs.empty());
    for (const auto& [f, g] : r.facePairs) {
        const bool touches = m.faces[f][0] == 0 || m.faces[f][1] == 0 || m.faces[f][2] == 0 || m.faces[g][0] == 0 ||
                             m.faces[g][1] == 0 || m.faces[g][2] == 0;
        CHECK(touches);  // every crossing involves a face around the moved vertex
    }
    // A crossing the input already had is not reported again.
    CHECK(checkInterpenetration(grown, grown).facePairs.empty());
}

TEST_CASE("sub-stepping stops a region before it passes through the mesh", "[growth][interpenetration]") {
    const mesh::TriangleMesh m = test::sphere(3, 30.0);
    std::vector<Vec3> grown = m.positions;
    const Vec3 axis = m.positions[0].normalized();
    for (std::size_t v = 0; v < grown.size(); ++v)
        if (m.positions[v].normalized().dot(axis) > 0.95)
            grown[v] = m.positions[v] - 75.0 * axis;  // a cap pushed through
    mesh::TriangleMesh direct = m;
    direct.positions = grown;
    const InterpenetrationReport before = checkInterpenetration(m, direct);
    CHECK_FALSE(before.clean());
    const PreventionResult p = preventInterpenetration(m, grown, {16, 4});
    CHECK(p.remaining.clean());
    CHECK_FALSE(p.frozenVertices.empty());
    CHECK(p.keptFraction > 0.0);
    CHECK(p.keptFraction < 1.0);
    for (std::size_t v = 0; v < grown.size(); ++v)
        if (grown[v] == m.positions[v]) CHECK(p.mesh.positions[v] == m.positions[v]);
}

TEST_CASE("a part that moves through where a vertex used to be is not a crossing", "[growth][interpenetration]") {
    // Sheet A (z = 0) moves up 5 mm; sheet B starts below it (z = -2) and follows it up to z = 2, always
    // behind. A's vertices' straight paths pierce B's final position, yet the sheets never meet.
    mesh::TriangleMesh m;
    for (double z : {0.0, -2.0})
        for (const auto& [x, y] : {std::pair{-10.0, -10.0}, {10.0, -10.0}, {10.0, 10.0}, {-10.0, 10.0}})
            m.positions.emplace_back(x, y, z);
    m.faces = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}};
    mesh::TriangleMesh after = m;
    for (int v = 0; v < 4; ++v) after.positions[v].z() += 5.0;
    for (int v = 4; v < 8; ++v) after.positions[v].z() += 4.0;
    CHECK(crossedVertices(m.positions, after, 1) == std::vector<int>{0, 1, 2, 3});  // the single straight check
    CHECK(crossedVertices(m.positions, after, 8).empty());
    CHECK(checkInterpenetration(m, after).clean());
    // B overtaking A does cross it (A's vertices, met within one interval of the crossing, may count too).
    for (int v = 4; v < 8; ++v) after.positions[v].z() = 9.0;
    const std::vector<int> overtaking = crossedVertices(m.positions, after, 8);
    for (int v = 4; v < 8; ++v) CHECK(std::count(overtaking.begin(), overtaking.end(), v) == 1);
}

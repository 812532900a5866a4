#include <catch2/catch.hpp>

#include "mesh/connected_components.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

// A big sphere, a tetrahedron far away and a lone triangle: components of 320, 4 and 1 faces.
TriangleMesh threeParts() {
    TriangleMesh m = test::icosphere(2, 10.0);
    for (TriangleMesh part : {test::tetra(), test::tetra()}) {
        const int base = static_cast<int>(m.positions.size());
        for (const Vec3& p : part.positions) m.positions.push_back(p + Vec3(50, 0, base));
        if (m.faces.size() > 320) part.faces.resize(1);
        for (const auto& f : part.faces) m.faces.emplace_back(f[0] + base, f[1] + base, f[2] + base);
    }
    return m;
}

}  // namespace

TEST_CASE("connectedComponents labels faces, largest first", "[mesh][components]") {
    const TriangleMesh m = threeParts();
    const Components c = connectedComponents(m);
    REQUIRE(c.sizes == std::vector<std::size_t>{320, 4, 1});
    CHECK(c.faceComponent.front() == 0);
    CHECK(c.faceComponent[320] == 1);
    CHECK(c.faceComponent.back() == 2);
}

TEST_CASE("keepLargestComponent and keepComponentsAbove drop faces and their vertices", "[mesh][components]") {
    TriangleMesh largest = threeParts();
    keepLargestComponent(largest);
    CHECK(largest.faceCount() == 320);
    CHECK(largest.vertexCount() == 162);
    largest.validate("largest");
    TriangleMesh above = threeParts();
    keepComponentsAbove(above, 2);
    CHECK(above.faceCount() == 324);
    CHECK(above.vertexCount() == 166);
    above.validate("above");
}

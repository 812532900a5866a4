// Edge topology: closed and outward, open, flipped.
#include <catch2/catch.hpp>

#include "mesh/mesh_topology.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

TEST_CASE("isClosedOutward: a closed outward sphere only", "[mesh][topology]") {
    const TriangleMesh sphere = test::icosphere(2, 10.0);
    CHECK(isClosedOutward(sphere));
    CHECK(isClosedOutward(test::tetra()) == (test::tetra().signedVolume() > 0));

    TriangleMesh inward = sphere;  // every face turned: closed, consistent, but inside out
    for (auto& f : inward.faces) std::swap(f[1], f[2]);
    CHECK_FALSE(isClosedOutward(inward));

    TriangleMesh oneFlipped = sphere;  // one face against its neighbours
    std::swap(oneFlipped.faces[5][1], oneFlipped.faces[5][2]);
    CHECK(countEdges(oneFlipped).inconsistentEdges == 3);
    CHECK_FALSE(isClosedOutward(oneFlipped));

    TriangleMesh open = sphere;  // a hole
    open.faces.erase(open.faces.begin());
    CHECK(countEdges(open).boundaryEdges == 3);
    CHECK_FALSE(isClosedOutward(open));

    CHECK_FALSE(isClosedOutward(TriangleMesh{}));
}

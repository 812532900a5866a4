#include <catch2/catch.hpp>

#include <sstream>

#include "core/error.h"
#include "mesh/off_reader.h"

using namespace likeness;
using namespace likeness::mesh;

TEST_CASE("OFF: comments, counts on the header line, polygons with colours", "[mesh][off]") {
    std::istringstream in(
        "# made by hand\nOFF 5 2 0\n0 0 0\n1 0 0 # corner\n1 1 0\n\n0 1 0\n0 0 1\n"
        "4 0 1 2 3 255 0 0\n3 0 1 4\n");
    const TriangleMesh m = readOff(in, "quad.off");
    CHECK(m.vertexCount() == 5);
    CHECK(m.faceCount() == 3);
    std::istringstream noff("NOFF\n3 1 0\n0 0 0 0 0 2\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
    const TriangleMesh n = readOff(noff, "n.off");
    REQUIRE(n.normals.size() == 3);
    CHECK(n.normals[0].isApprox(Vec3(0, 0, 1)));
    std::istringstream bad("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 x\n");
    CHECK_THROWS_WITH(readOff(bad, "bad.off"), Catch::Contains("bad.off") && Catch::Contains("line 6"));
}

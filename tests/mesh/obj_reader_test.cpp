#include <catch2/catch.hpp>

#include <sstream>

#include "core/error.h"
#include "mesh/obj_reader.h"

using namespace likeness;
using namespace likeness::mesh;

TEST_CASE("OBJ: all face forms, negative indices and fan triangulation", "[mesh][obj]") {
    std::istringstream in(
        "# a quad and a triangle\nmtllib x.mtl\no quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\n"
        "vn 0 0 2\nusemtl skin\ns off\nf 1/1/1 2/1/1 3/1/1 4/1/1 # quad\nv 0 0 1\nf -5//1 -4//1 -1//1\n");
    const TriangleMesh m = readObj(in, "quad.obj");
    CHECK(m.vertexCount() == 5);
    REQUIRE(m.faceCount() == 3);
    CHECK(m.faces[0] == Eigen::Vector3i(0, 1, 2));
    CHECK(m.faces[1] == Eigen::Vector3i(0, 2, 3));
    CHECK(m.faces[2] == Eigen::Vector3i(0, 1, 4));
    REQUIRE(m.normals.size() == 5);
    CHECK(m.normals[0].isApprox(Vec3(0, 0, 1)));
}

TEST_CASE("OBJ: plain and v/vt faces keep no normals; errors give the line", "[mesh][obj]") {
    std::istringstream in("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1/1 2/2 3/3\n");
    const TriangleMesh m = readObj(in, "plain.obj");
    CHECK(m.faceCount() == 1);
    CHECK(m.normals.empty());
    std::istringstream bad("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 -4\n");
    CHECK_THROWS_WITH(readObj(bad, "bad.obj"),
                      Catch::Contains("bad.obj") && Catch::Contains("line 5") && Catch::Contains("out of range"));
}

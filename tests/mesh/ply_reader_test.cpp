#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "mesh/ply_reader.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

template <typename T>
void putBig(std::string& s, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    for (std::size_t k = sizeof(T); k-- > 0;) s += b[k];
}

}  // namespace

TEST_CASE("PLY ASCII: skips unknown properties and elements, triangulates polygons", "[mesh][ply]") {
    std::istringstream in(
        "ply\r\nformat ascii 1.0\r\ncomment units mm\r\nelement vertex 4\r\nproperty double x\r\nproperty uchar red\r\n"
        "property double y\r\nproperty list uchar float junk\r\nproperty double z\r\nproperty float nx\r\n"
        "property float ny\r\nproperty float nz\r\nelement material 2\r\nproperty int id\r\n"
        "element face 1\r\nproperty uchar flags\r\nproperty list int uint vertex_indices\r\nend_header\r\n"
        "0 255 0 2 1.5 2.5 0 0 0 3\r\n1 0 0 0 0 0 0 1\r\n1 0 1 1 9 0 0 0 1\r\n0 0 1 0 0 0 0 1\r\n7\r\n8\r\n"
        "5 4 0 1 2 3\r\n");
    const TriangleMesh m = readPly(in, "quad.ply");
    CHECK(m.vertexCount() == 4);
    CHECK(m.faceCount() == 2);
    CHECK(m.positions[2].isApprox(Vec3(1, 1, 0)));
    REQUIRE(m.normals.size() == 4);
    CHECK(m.normals[0].isApprox(Vec3(0, 0, 1)));
}

TEST_CASE("PLY binary big-endian with int16 counts and uint indices", "[mesh][ply]") {
    std::string s =
        "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element edge 1\nproperty int a\nproperty int b\n"
        "element face 1\nproperty list short uint vertex_indices\nend_header\n";
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    for (float f : xyz) putBig(s, f);
    putBig<std::int32_t>(s, 0);
    putBig<std::int32_t>(s, 1);
    putBig<std::int16_t>(s, 3);
    for (std::uint32_t i : {0u, 1u, 2u}) putBig(s, i);
    std::istringstream in(s);
    const TriangleMesh m = readPly(in, "be.ply");
    CHECK(m.faceCount() == 1);
    CHECK(m.positions[1] == Vec3(1, 0, 0));
    std::istringstream cut(s.substr(0, s.size() - 2));
    CHECK_THROWS_WITH(readPly(cut, "cut.ply"), Catch::Contains("cut.ply") && Catch::Contains("byte"));
}

TEST_CASE("PLY header: a note without 'comment' before the elements is read past, not after", "[mesh][ply]") {
    const std::string body = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    const std::string elements =
        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar uint vertex_indices\n";
    // The third line of Wuson.ply in Debian's assimp-testmodels, as Blender 2.47 wrote it.
    std::istringstream blender("ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org, source file: \n" +
                               elements + body);
    CHECK(readPly(blender, "wuson.ply").faceCount() == 1);
    std::istringstream late(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "propery float z\nelement face 1\nproperty list uchar uint vertex_indices\n" +
        body);
    CHECK_THROWS_WITH(readPly(late, "late.ply"),
                      Catch::Contains("late.ply") && Catch::Contains("'propery'") && Catch::Contains("line 6"));
    std::istringstream junk("ply\nformat ascii 1.0\n\x01\x02junk\n" + elements + body);
    CHECK_THROWS_WITH(readPly(junk, "junk.ply"), Catch::Contains("junk.ply") && Catch::Contains("line 3"));
}

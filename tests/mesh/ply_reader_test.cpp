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

#include <catch2/catch.hpp>

#include <sstream>

#include "core/error.h"
#include "mesh/ply_reader.h"
#include "mesh/ply_writer.h"
#include "mesh/remove_unreferenced_vertices.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

TriangleMesh colouredTriangles() {
    TriangleMesh m;
    m.positions = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(0, 10, 0), Vec3(10, 10, 5), Vec3(99, 99, 99)};
    m.faces = {{0, 1, 2}, {1, 3, 2}};
    m.colors = {Rgb8{255, 0, 0}, Rgb8{0, 255, 0}, Rgb8{0, 0, 255}, Rgb8{12, 34, 56}, Rgb8{1, 2, 3}};
    m.computeVertexNormals();
    return m;
}

}  // namespace

TEST_CASE("PLY vertex colours round-trip in binary and ASCII", "[mesh][ply][colors]") {
    const TriangleMesh m = colouredTriangles();
    for (bool binary : {true, false}) {
        INFO((binary ? "binary" : "ascii"));
        std::ostringstream out;
        PlyWriteOptions o;
        o.binary = binary;
        writePly(out, m, o);
        CHECK(out.str().find("property uchar red\nproperty uchar green\nproperty uchar blue\n") != std::string::npos);
        std::istringstream in(out.str());
        const TriangleMesh back = readPly(in, "colours.ply");
        CHECK(back.colors == m.colors);
        CHECK(back.faces == m.faces);
        REQUIRE(back.normals.size() == m.normals.size());
    }
    std::ostringstream plain;
    PlyWriteOptions noColours;
    noColours.withColors = false;
    writePly(plain, m, noColours);
    CHECK(plain.str().find("red") == std::string::npos);
    std::istringstream in(plain.str());
    CHECK(readPly(in, "plain.ply").colors.empty());
}

TEST_CASE("PLY float colours in 0..1 are read as 8-bit", "[mesh][ply][colors]") {
    std::istringstream in(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property float red\nproperty float green\nproperty float blue\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n"
        "0 0 0 1 0 0.5\n1 0 0 0 1 2\n0 1 0 0 0 -1\n3 0 1 2\n");
    const TriangleMesh m = readPly(in, "float.ply");
    REQUIRE(m.colors.size() == 3);
    CHECK(m.colors[0] == Rgb8{255, 0, 128});
    CHECK(m.colors[1] == Rgb8{0, 255, 255});  // clamped
    CHECK(m.colors[2] == Rgb8{0, 0, 0});
}

TEST_CASE("colours stay with their vertices through cleanup and are validated", "[mesh][colors]") {
    TriangleMesh m = colouredTriangles();
    CHECK(removeUnreferencedVertices(m) == 1);  // vertex 4 is unused
    CHECK(m.colors.size() == 4);
    CHECK(m.colors[3] == Rgb8{12, 34, 56});
    m.colors.pop_back();
    CHECK_THROWS_AS(m.validate("test"), Error);
}

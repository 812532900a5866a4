#include <catch2/catch.hpp>

#include <sstream>

#include "core/error.h"
#include "mesh/obj_reader.h"
#include "mesh/off_reader.h"
#include "mesh/ply_reader.h"
#include "mesh/polygon_list.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

// A comb of three unit-wide teeth 3 high on a unit-high base, counter-clockwise in z = 0: 12 corners,
// area 5 + 3 * 2 = 11. A fan from the first corner covers the gaps too (area 23).
const char* kCombVertices[] = {"0 0 0", "5 0 0", "5 3 0", "4 3 0", "4 1 0", "3 1 0",
                               "3 3 0", "2 3 0", "2 1 0", "1 1 0", "1 3 0", "0 3 0"};
constexpr double kCombArea = 11.0;

std::string objComb(const std::string& face) {
    std::string s;
    for (const char* v : kCombVertices) s += std::string("v ") + v + "\n";
    return s + face;
}

}  // namespace

TEST_CASE("OBJ, OFF and PLY: a concave polygon keeps its area", "[mesh][polygon]") {
    std::istringstream obj(objComb("f 1 2 3 4 5 6 7 8 9 10 11 12\n"));
    const TriangleMesh a = readObj(obj, "comb.obj");
    CHECK(a.faceCount() == 10);
    CHECK(a.area() == Approx(kCombArea));

    std::string off = "OFF\n12 1 0\n";
    for (const char* v : kCombVertices) off += std::string(v) + "\n";
    std::istringstream offIn(off + "12 0 1 2 3 4 5 6 7 8 9 10 11\n");
    CHECK(readOff(offIn, "comb.off").area() == Approx(kCombArea));

    // Faces before vertices: PLY allows any element order, so triangulation waits for the positions.
    std::string ply =
        "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
        "element vertex 12\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
        "12 0 1 2 3 4 5 6 7 8 9 10 11\n";
    for (const char* v : kCombVertices) ply += std::string(v) + "\n";
    std::istringstream plyIn(ply);
    CHECK(readPly(plyIn, "comb.ply").area() == Approx(kCombArea));
}

TEST_CASE("readers drop repeated corners and the faces they would leave without area", "[mesh][polygon]") {
    std::string face = "f 1 2 3";
    for (int k = 0; k < 234; ++k) face += " 3";
    face += " 4 5 6 7 8 9 10 11 12 12 1\nf 2 2 2\n";
    std::istringstream obj(objComb(face));
    const TriangleMesh m = readObj(obj, "repeats.obj");
    CHECK(m.faceCount() == 10);  // a fan gave 247, 237 of them without area
    CHECK(m.area() == Approx(kCombArea));

    // The tally behind the reader's warning.
    detail::PolygonList polygons("line");
    const std::vector<int> repeated = {0, 1, 1, 1, 2, 0}, flat = {1, 1, 1};
    polygons.add(repeated, 7);
    polygons.add(flat, 8);
    TriangleMesh t;
    t.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    const PolygonDrops drops = polygons.triangulate(t, "tally.obj");
    CHECK(t.faceCount() == 1);
    CHECK(drops.corners == 3 + 2);
    CHECK(drops.triangles == 1);
}

TEST_CASE("readers refuse a polygon with more corners than the limit, naming the file and line", "[mesh][polygon]") {
    std::string face = "f";
    for (std::size_t k = 0; k <= detail::kMaxPolygonCorners; ++k) face += k % 2 ? " 1" : " 2";
    std::istringstream obj("v 0 0 0\nv 1 0 0\n\n" + face + "\n");
    CHECK_THROWS_WITH(readObj(obj, "huge.obj"), Catch::Contains("huge.obj") && Catch::Contains("65537 corners") &&
                                                    Catch::Contains("65536 allowed") && Catch::Contains("line 4"));
    std::istringstream off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n70000 0 1 2\n");
    CHECK_THROWS_WITH(readOff(off, "huge.off"), Catch::Contains("huge.off") && Catch::Contains("line 6"));
}

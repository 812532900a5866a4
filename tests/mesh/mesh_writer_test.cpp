#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/mesh_topology.h"
#include "mesh/mesh_writer.h"
#include "mesh/obj_writer.h"
#include "mesh/ply_writer.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

// A unit tetrahedron, outward oriented, with normals and (u,v).
TriangleMesh tetra() {
    TriangleMesh m;
    m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    m.uvs = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0.5, 0.5)};
    m.computeVertexNormals();
    return m;
}

}  // namespace

TEST_CASE("mesh measures: area, volume, topology of a closed tetrahedron", "[mesh]") {
    const TriangleMesh m = tetra();
    CHECK(m.signedVolume() == Approx(1.0 / 6.0));
    CHECK(m.area() == Approx(1.5 + std::sqrt(3.0) / 2.0));
    const EdgeCounts e = countEdges(m);
    CHECK(e.edges == 6);
    CHECK(e.boundaryEdges == 0);
    CHECK(e.inconsistentEdges == 0);
    CHECK(boundaryLoops(m).empty());
    TriangleMesh open = m;
    open.faces.pop_back();
    CHECK(countEdges(open).boundaryEdges == 3);
    REQUIRE(boundaryLoops(open).size() == 1);
    CHECK(boundaryLoops(open)[0].size() == 3);
}

TEST_CASE("binary PLY holds the header counts and float payload", "[mesh][ply]") {
    const TriangleMesh m = tetra();
    std::ostringstream out;
    writePly(out, m);
    const std::string bytes = out.str();
    const auto end = bytes.find("end_header\n");
    REQUIRE(end != std::string::npos);
    const std::string header = bytes.substr(0, end);
    CHECK(header.find("element vertex 4") != std::string::npos);
    CHECK(header.find("element face 4") != std::string::npos);
    CHECK(header.find("property float u") != std::string::npos);
    const std::size_t payload = bytes.size() - end - std::strlen("end_header\n");
    CHECK(payload == 4 * (3 + 3 + 2) * sizeof(float) + 4 * (1 + 3 * sizeof(std::int32_t)));
    float x1;
    std::memcpy(&x1, bytes.data() + end + 11 + 8 * sizeof(float), sizeof(float));  // vertex 1, x
    CHECK(x1 == 1.0f);
}

TEST_CASE("ASCII PLY and OBJ list every vertex and face", "[mesh][obj]") {
    const TriangleMesh m = tetra();
    std::ostringstream ply, obj;
    writePly(ply, m, {false, true, true});
    writeObj(obj, m);
    CHECK(ply.str().find("format ascii 1.0") != std::string::npos);
    CHECK(ply.str().find("\n3 1 2 3\n") != std::string::npos);
    CHECK(obj.str().find("\nf 2/2/2 3/3/3 4/4/4\n") != std::string::npos);
    std::size_t vlines = 0;
    std::istringstream in(obj.str());
    for (std::string line; std::getline(in, line);) vlines += line.rfind("v ", 0) == 0;
    CHECK(vlines == 4);
}

TEST_CASE("writing by extension, and errors that name the file", "[mesh]") {
    const TriangleMesh m = tetra();
    const std::string path = (std::filesystem::temp_directory_path() / "likeness_tetra.ply").string();
    writeMesh(path, m);
    CHECK(readFile(path).rfind("ply\n", 0) == 0);
    std::filesystem::remove(path);
    CHECK_THROWS_WITH(writeMesh("face.xyz", m), Catch::Contains("face.xyz") && Catch::Contains("unknown mesh extension"));
    TriangleMesh broken = m;
    broken.faces.push_back({0, 1, 9});
    CHECK_THROWS_WITH(broken.validate("broken.ply"), Catch::Contains("broken.ply") && Catch::Contains("vertex 9"));
}

#include <catch2/catch.hpp>

#include <string>

#include "core/error.h"
#include "mesh/mesh_reader.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

std::string gltfData(const char* file) {
    return std::string(LIKENESS_SOURCE_DIR) + "/tests/data/mesh/gltf/" + file;
}

}  // namespace

// Hand-made files, each a unit square in z = 0 drawn once per primitive (tests/data/mesh/gltf/).
TEST_CASE("glTF: triangle lists, strips and fans are read; points and lines are skipped", "[mesh][gltf]") {
    // Nodes at z = 0, 1, 2 hold TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN; z = 3 and 4 a line and points.
    const TriangleMesh m = readMesh(gltfData("mixed_modes.gltf"));
    REQUIRE(m.faceCount() == 6);
    CHECK(m.area() == Approx(3.0));
    for (const auto& f : m.faces) {  // the strip's alternate triangles are turned back, so all face +z
        const Vec3 n = (m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]);
        CHECK(n.z() == Approx(1.0));
        CHECK(m.positions[f[0]].z() < 2.5);
    }
}

TEST_CASE("glTF: files it cannot read say why", "[mesh][gltf]") {
    CHECK_THROWS_WITH(readMesh(gltfData("lines_only.gltf")),
                      Catch::Contains("lines_only.gltf") && Catch::Contains("only point and line primitives"));
    CHECK_THROWS_WITH(readMesh(gltfData("version_1.gltf")),
                      Catch::Contains("version_1.gltf") && Catch::Contains("glTF 1.0 is not supported"));
    CHECK_THROWS_WITH(readMesh(gltfData("draco_required.gltf")),
                      Catch::Contains("draco_required.gltf") && Catch::Contains("Draco-compressed meshes"));
}

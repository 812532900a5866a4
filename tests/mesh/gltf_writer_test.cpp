#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/gltf_reader.h"
#include "mesh/gltf_writer.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

std::vector<NamedMesh> threeNodeScene() {
    TriangleMesh skull = test::icosphere(2, 95.0);
    skull.computeVertexNormals();
    TriangleMesh face = test::icosphere(1, 110.0);
    TriangleMesh dowels = test::tetra();
    dowels.normals.clear();
    return {{"skull", skull}, {"face-normal", face}, {"dowels", dowels}};
}

}  // namespace

TEST_CASE("glTF scene: three named nodes written as .glb and .gltf and read back", "[mesh][gltf]") {
    const auto scene = threeNodeScene();
    for (const std::string ext : {".glb", ".gltf"}) {
        const std::string path = test::tempPath("scene" + ext);
        writeGltfScene(path, scene);
        const std::string bytes = readFile(path);
        CHECK((ext == ".glb") == (bytes.rfind("glTF", 0) == 0));
        if (ext == ".gltf") CHECK(bytes.find("data:application/octet-stream;base64,") != std::string::npos);
        std::ifstream in(path, std::ios::binary);
        const auto back = readGltfScene(in, path);
        std::filesystem::remove(path);
        REQUIRE(back.size() == 3);
        for (std::size_t i = 0; i < 3; ++i) {
            CHECK(back[i].name == scene[i].name);
            CHECK(back[i].mesh.faceCount() == scene[i].mesh.faceCount());
            REQUIRE(back[i].mesh.vertexCount() == scene[i].mesh.vertexCount());
            for (std::size_t v = 0; v < scene[i].mesh.vertexCount(); ++v)
                CHECK((back[i].mesh.positions[v] - scene[i].mesh.positions[v]).norm() < 1e-4);
        }
        CHECK(back[0].mesh.normals.size() == back[0].mesh.vertexCount());
        CHECK(back[2].mesh.normals.empty());
    }
}

TEST_CASE("glTF reader: node transforms apply, merged mesh holds every primitive", "[mesh][gltf]") {
    // One triangle referenced by two nodes: a parent translated by (10,0,0) with a child scaled by 2.
    const std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
      "nodes":[{"name":"parent","mesh":0,"translation":[10,0,0],"children":[1]},{"name":"child","mesh":0,"scale":[2,2,2]}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    std::istringstream in(gltf);
    const auto scene = readGltfScene(in, "t.gltf");
    REQUIRE(scene.size() == 2);
    CHECK(scene[0].mesh.positions[1].isApprox(Vec3(11, 0, 0)));
    CHECK(scene[1].name == "child");
    CHECK(scene[1].mesh.positions[1].isApprox(Vec3(12, 0, 0)));
    std::istringstream again(gltf);
    CHECK(readGltf(again, "t.gltf").faceCount() == 2);
    CHECK_THROWS_WITH(writeGltfScene("scene.fbx", threeNodeScene()), Catch::Contains("scene.fbx"));
}

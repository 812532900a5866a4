#include <catch2/catch.hpp>

#include <filesystem>

#include "core/error.h"
#include "core/log.h"
#include "mesh/mesh_reader.h"
#include "mesh/mesh_topology.h"
#include "mesh/mesh_writer.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

TEST_CASE("every format round-trips: positions to float precision, same faces", "[mesh][io]") {
    TriangleMesh sphere = test::icosphere(2, 87.5);
    sphere.positions[0] += Vec3(0.123456, -0.5, 1e-3);  // not all on float-friendly values
    for (const std::string ext : {".obj", ".ply", ".stl", ".off", ".gltf", ".glb"}) {
        INFO(ext);
        const std::string path = test::tempPath("roundtrip" + ext);
        writeMesh(path, sphere);
        const TriangleMesh back = readMesh(path);
        std::filesystem::remove(path);
        REQUIRE(back.faceCount() == sphere.faceCount());
        REQUIRE(back.vertexCount() == sphere.vertexCount());  // STL is re-welded to the same vertices
        CHECK(countEdges(back).boundaryEdges == 0);
        // STL welding keeps first-appearance order; match by face corners, which works for every format.
        double worst = 0.0;
        for (std::size_t f = 0; f < sphere.faceCount(); ++f)
            for (int k = 0; k < 3; ++k)
                worst =
                    std::max(worst, (back.positions[back.faces[f][k]] - sphere.positions[sphere.faces[f][k]]).norm());
        CHECK(worst < 1e-5 * 100.0);
        CHECK(back.signedVolume() == Approx(sphere.signedVolume()).epsilon(1e-5));
    }
}

TEST_CASE("readMesh: scale, unknown extension, missing file", "[mesh][io]") {
    const std::string path = test::tempPath("cm.off");
    writeMesh(path, test::icosphere(1, 9.5));  // a 19 cm "skull" written in cm
    const TriangleMesh mm = readMesh(path, {10.0});
    CHECK(mm.bounds().size().maxCoeff() == Approx(190.0).epsilon(1e-6));
    CHECK_THROWS_WITH(readMesh(path, {-1.0}), Catch::Contains("scale"));
    std::filesystem::remove(path);
    CHECK_THROWS_WITH(readMesh(path), Catch::Contains(path) && Catch::Contains("cannot open"));
    CHECK_THROWS_WITH(readMesh("head.fbx"), Catch::Contains("head.fbx") && Catch::Contains("unknown mesh extension"));
}

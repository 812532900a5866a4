#include <catch2/catch.hpp>

#include "mesh/decimate.h"
#include "mesh/mesh_topology.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

TEST_CASE("decimate reaches the target on a closed sphere and keeps it closed", "[mesh][decimate]") {
    const TriangleMesh sphere = test::icosphere(4, 100.0);  // 5120 faces
    DecimateOptions options;
    options.targetFaces = 1000;
    const DecimateResult r = decimate(sphere, options);
    CHECK(r.faces == r.mesh.faceCount());
    CHECK(r.faces <= 1000);
    CHECK(r.faces >= 900);
    const EdgeCounts e = countEdges(r.mesh);
    CHECK(e.boundaryEdges == 0);
    CHECK(e.nonManifoldEdges == 0);
    CHECK(r.mesh.vertexCount() == r.faces / 2 + 2);  // Euler: a closed genus-0 surface
    CHECK(r.errorMm > 0.0);
    CHECK(r.errorMm < 5.0);
    CHECK(r.mesh.signedVolume() == Approx(sphere.signedVolume()).epsilon(0.03));
    r.mesh.validate("decimated");
}

TEST_CASE("decimate welds a triangle soup first and leaves small meshes alone", "[mesh][decimate]") {
    const TriangleMesh sphere = test::icosphere(3, 10.0);
    TriangleMesh soup;
    for (const auto& f : sphere.faces) {
        const int b = static_cast<int>(soup.positions.size());
        for (int k = 0; k < 3; ++k) soup.positions.push_back(sphere.positions[f[k]]);
        soup.faces.emplace_back(b, b + 1, b + 2);
    }
    DecimateOptions options;
    options.targetFaces = 300;
    const DecimateResult r = decimate(soup, options);
    CHECK(r.faces <= 300);
    CHECK(r.faces >= 270);
    CHECK(countEdges(r.mesh).boundaryEdges == 0);
    options.targetFaces = 100000;
    CHECK(decimate(sphere, options).faces == sphere.faceCount());
}

#include <catch2/catch.hpp>

#include "mesh/vertex_normals.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

TEST_CASE("angle-weighted normals: radial on a sphere, independent of triangulation", "[mesh][normals]") {
    TriangleMesh sphere = test::icosphere(2, 5.0);
    computeAngleWeightedNormals(sphere);
    for (std::size_t i = 0; i < sphere.vertexCount(); ++i)
        CHECK(sphere.normals[i].dot(sphere.positions[i].normalized()) > 0.995);

    // The corner of a cube: three faces, one split into many thin triangles. Area weighting
    // stays fair here but angle weighting must give exactly (1,1,1)/sqrt 3 at the corner.
    TriangleMesh corner;
    corner.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    corner.faces = {{0, 2, 1}, {0, 3, 2}};  // faces in the z=0 and x=0 planes (normals -z, -x)
    const int fan = 8;                      // the y=0 face (normal -y) as a fan from the corner
    for (int k = 0; k <= fan; ++k) {
        const double t = k / static_cast<double>(fan);
        corner.positions.push_back(Vec3(1 - t, 0, t));
    }
    for (int k = 0; k < fan; ++k) corner.faces.push_back({0, 4 + k, 5 + k});
    computeAngleWeightedNormals(corner);
    CHECK(corner.normals[0].isApprox(-Vec3(1, 1, 1).normalized(), 1e-9));
}

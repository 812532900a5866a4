#include <catch2/catch.hpp>

#include "mesh/taubin_smooth.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

struct RadiusStats {
    double mean = 0, variance = 0;
};

RadiusStats radii(const TriangleMesh& m) {
    RadiusStats s;
    for (const Vec3& p : m.positions) s.mean += p.norm();
    s.mean /= m.positions.size();
    for (const Vec3& p : m.positions) s.variance += (p.norm() - s.mean) * (p.norm() - s.mean);
    s.variance /= m.positions.size();
    return s;
}

}  // namespace

TEST_CASE("Taubin smoothing removes noise from a sphere without shrinking it", "[mesh][smooth]") {
    TriangleMesh m = test::noisy(test::icosphere(4, 100.0), 1.0);
    const RadiusStats before = radii(m);
    taubinSmooth(m, {});
    const RadiusStats after = radii(m);
    CHECK(after.variance < 0.2 * before.variance);
    CHECK(after.mean > 0.99 * before.mean);
    CHECK(after.mean < 1.01 * before.mean);
}

TEST_CASE("Taubin smoothing keeps boundary vertices fixed when asked", "[mesh][smooth]") {
    TriangleMesh m = test::noisy(test::icosphere(3, 100.0), 1.0);
    std::vector<Eigen::Vector3i> kept;  // open the sphere: drop the faces above z = 80
    for (const auto& f : m.faces)
        if (m.positions[f[0]].z() < 80 && m.positions[f[1]].z() < 80 && m.positions[f[2]].z() < 80) kept.push_back(f);
    m.faces = kept;
    const TriangleMesh before = m;
    taubinSmooth(m, {0.5, -0.53, 5, true});
    std::size_t moved = 0, fixedBoundary = 0;
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        if (m.positions[i] == before.positions[i])
            ++fixedBoundary;
        else
            ++moved;
    }
    CHECK(moved > 0);
    CHECK(fixedBoundary > 0);  // the rim and the unused cap vertices
    TriangleMesh free = before;
    taubinSmooth(free, {0.5, -0.53, 5, false});
    std::size_t freeFixed = 0;
    for (std::size_t i = 0; i < free.vertexCount(); ++i) freeFixed += free.positions[i] == before.positions[i];
    CHECK(freeFixed < fixedBoundary);
}

#include <catch2/catch.hpp>

#include "volume/volume.h"

using namespace likeness;
using namespace likeness::volume;

TEST_CASE("index and world transforms are inverse and include spacing, origin and direction", "[volume]") {
    const Mat3 d = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const Volume v(Vec3i(4, 5, 6), Vec3(0.5, 1.0, 2.0), Vec3(10, -20, 30), d);
    CHECK(v.voxelCount() == 120u);
    CHECK((v.indexToWorld(Vec3::Zero()) - Vec3(10, -20, 30)).norm() < 1e-12);
    CHECK((v.indexToWorld(Vec3(0, 0, 1)) - v.origin() - 2.0 * d.col(2)).norm() < 1e-12);
    const Vec3 ijk(1.25, 3.5, 4.75);
    CHECK((v.worldToIndex(v.indexToWorld(ijk)) - ijk).norm() < 1e-12);
    CHECK(v.index(3, 4, 5) == 119u);
}

TEST_CASE("trilinear sampling reproduces a linear field and returns `outside` beyond the grid", "[volume]") {
    Volume v(Vec3i(5, 4, 3), Vec3(1.0, 2.0, 3.0), Vec3(-1, 0, 1));
    auto f = [](const Vec3& p) { return 2.0 * p.x() - 0.5 * p.y() + 0.25 * p.z() + 7.0; };
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i) v.at(i, j, k) = static_cast<float>(f(v.indexToWorld(Vec3(i, j, k))));
    for (const Vec3& ijk : {Vec3(0.3, 0.7, 1.9), Vec3(4, 3, 2), Vec3(0, 0, 0), Vec3(3.99, 0.01, 1.5)}) {
        const Vec3 p = v.indexToWorld(ijk);
        CHECK(v.sample(p) == Approx(f(p)).epsilon(1e-5));
        CHECK(v.sampleIndex(ijk) == Approx(f(p)).epsilon(1e-5));
    }
    CHECK(v.sampleIndex(Vec3(-0.01, 1, 1), -5.0f) == -5.0f);
    CHECK(v.sampleIndex(Vec3(1, 3.01, 1), -5.0f) == -5.0f);
    CHECK(v.sampleIndex(Vec3(1, 1, std::nan("")), -5.0f) == -5.0f);
}

TEST_CASE("a single-slice volume samples bilinearly", "[volume]") {
    Volume v(Vec3i(2, 2, 1));
    v.at(0, 0, 0) = 0.0f;
    v.at(1, 0, 0) = 1.0f;
    v.at(0, 1, 0) = 2.0f;
    v.at(1, 1, 0) = 3.0f;
    CHECK(v.sampleIndex(Vec3(0.5, 0.5, 0.0)) == Approx(1.5));
}

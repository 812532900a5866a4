#include <catch2/catch.hpp>

#include <filesystem>

#include "mesh/mesh_reader.h"
#include "mesh/skull_scale.h"
#include "shared_data.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

namespace {

TriangleMesh boxOf(const Vec3& size) {
    TriangleMesh m = test::tetra();
    for (Vec3& p : m.positions) p = p.cwiseProduct(size);
    return m;
}

}  // namespace

TEST_CASE("suggestSkullScale prefers standard units, else maps the largest axis to 200 mm", "[mesh][scale]") {
    const Vec3 skullMm(140, 200, 185);
    CHECK(suggestSkullScale(boxOf(skullMm)) == 1.0);
    CHECK(suggestSkullScale(boxOf(skullMm / 10.0)) == 10.0);
    CHECK(suggestSkullScale(boxOf(skullMm / 1000.0)) == 1000.0);
    CHECK(suggestSkullScale(boxOf(skullMm / 25.4)) == 25.4);
    CHECK(suggestSkullScale(boxOf(Vec3(8.7, 13.9, 12.1))) == Approx(200.0 / 13.9));
    CHECK(plausibleSkullSize(boxOf(skullMm).bounds()));
    CHECK_FALSE(plausibleSkullSize(boxOf(skullMm / 10.0).bounds()));
}

TEST_CASE("skull-yahoo (arbitrary units) is plausible in mm after the suggested scale", "[mesh][scale][shared]") {
    const std::string path = likeness::testing::sharedDataFile("skull-yahoo/skull.obj");
    const TriangleMesh raw = readMesh(path, {1.0, true, false});
    const double scale = suggestSkullScale(raw);
    CHECK(scale == Approx(14.4).margin(1.0));  // README: ~1 unit = 15 mm
    const TriangleMesh mm = readMesh(path, {scale, true});
    const Vec3 size = mm.bounds().size();
    INFO("size " << size.transpose());
    CHECK(size.minCoeff() >= 120.0);
    CHECK(size.maxCoeff() <= 220.0);
    CHECK(plausibleSkullSize(mm.bounds()));
}

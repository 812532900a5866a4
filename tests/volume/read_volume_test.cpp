#include <catch2/catch.hpp>

#include "core/error.h"
#include "test_volumes.h"
#include "volume/read_volume.h"

using namespace likeness;
using namespace likeness::volume;
using Catch::Matchers::Contains;

TEST_CASE("readVolume dispatches by extension and agrees across formats", "[volume][read]") {
    const likeness::testing::ScratchDir dir("dispatch");
    const std::vector<int> values = {1, -2, 3, -4, 5, -6, 7, -8};
    const std::string le = likeness::testing::int16Bytes(values, false);
    dir.write("v.raw", le);
    std::string inr =
        "#INRIMAGE-4#{\nXDIM=2\nYDIM=2\nZDIM=2\nTYPE=signed fixed\nPIXSIZE=16 bits\nCPU=pc\n"
        "VX=1\nVY=2\nVZ=3\n";
    inr += std::string(252 - inr.size(), '\n') + "##}\n" + le;
    const std::vector<std::string> paths = {
        dir.write("v.NRRD",
                  "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nspacings: 1 2 3\nendian: little\n"
                  "encoding: raw\n\n" +
                      le),
        dir.write("v.nhdr",
                  "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nspacings: 1 2 3\nendian: little\n"
                  "encoding: raw\ndata file: v.raw\n"),
        dir.write("v.mhd",
                  "NDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 2 3\nElementType = MET_SHORT\n"
                  "ElementDataFile = v.raw\n"),
        dir.write("v.mha",
                  "NDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 2 3\nElementType = MET_SHORT\n"
                  "ElementDataFile = LOCAL\n" +
                      le),
        dir.write("v.inr", inr),
    };
    for (const std::string& p : paths) {
        INFO(p);
        const Volume v = readVolume(p);
        CHECK(v.dims() == Vec3i(2, 2, 2));
        CHECK(v.spacing() == Vec3(1, 2, 3));
        for (int q = 0; q < 8; ++q) CHECK(v.voxels()[q] == static_cast<float>(values[q]));
    }
    RawOptions raw;
    raw.dims = Vec3i(2, 2, 2);
    raw.spacing = Vec3(1, 2, 3);
    const Volume v = readVolume(dir.file("v.raw"), {raw});
    CHECK(v.at(1, 1, 1) == -8.0f);
    CHECK_THROWS_WITH(readVolume(dir.file("v.raw")), Contains("v.raw") && Contains("unknown volume format"));
}

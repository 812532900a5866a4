#include <catch2/catch.hpp>

#include "core/error.h"
#include "test_volumes.h"
#include "volume/metaimage_reader.h"

using namespace likeness;
using namespace likeness::volume;
using Catch::Matchers::Contains;
using likeness::testing::int16Bytes;
using likeness::testing::ScratchDir;

namespace {

const std::vector<int> kValues = {-1000, -500, 0, 40, 700, 1200, 3000, -1, 5, 6, 7, 8};  // 3 x 2 x 2

}  // namespace

TEST_CASE("MetaImage .mha with LOCAL big-endian data", "[volume][metaimage]") {
    const ScratchDir dir("mha");
    const std::string header =
        "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = True\n"
        "CompressedData = False\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 1 2 3\n"
        "ElementSpacing = 0.8 0.9 2.5\nDimSize = 3 2 2\nElementType = MET_SHORT\n"
        "ElementDataFile = LOCAL\n";
    const Volume v = readMetaImage(dir.write("v.mha", header + int16Bytes(kValues, true)));
    REQUIRE(v.dims() == Vec3i(3, 2, 2));
    CHECK(v.spacing() == Vec3(0.8, 0.9, 2.5));
    CHECK(v.origin() == Vec3(1, 2, 3));
    CHECK((v.direction().col(0) - Vec3(0, 1, 0)).norm() < 1e-12);  // first triple: direction of axis i
    CHECK((v.direction().col(1) - Vec3(-1, 0, 0)).norm() < 1e-12);
    for (int q = 0; q < 12; ++q) CHECK(v.voxels()[q] == static_cast<float>(kValues[q]));
}

TEST_CASE("MetaImage .mhd with a detached file, a slice list and a pattern", "[volume][metaimage]") {
    const ScratchDir dir("mhd");
    const std::string head =
        "NDims = 3\nDimSize = 3 2 2\nElementSpacing = 1 1 2\nElementByteOrderMSB = False\n"
        "ElementType = MET_SHORT\n";
    const std::string bytes = int16Bytes(kValues, false);
    auto check = [&](const Volume& v) {
        REQUIRE(v.dims() == Vec3i(3, 2, 2));
        for (int q = 0; q < 12; ++q) CHECK(v.voxels()[q] == static_cast<float>(kValues[q]));
    };
    dir.write("v.raw", "0123" + bytes);
    check(readMetaImage(dir.write("v.mhd", head + "HeaderSize = 4\nElementDataFile = v.raw\n")));
    check(readMetaImage(dir.write("tail.mhd", head + "HeaderSize = -1\nElementDataFile = v.raw\n")));
    dir.write("z0.raw", bytes.substr(0, 12));
    dir.write("z1.raw", bytes.substr(12));
    check(readMetaImage(dir.write("list.mhd", head + "ElementDataFile = LIST\nz0.raw\nz1.raw\n")));
    check(readMetaImage(dir.write("pattern.mhd", head + "ElementDataFile = z%d.raw 0 1 1\n")));
}

TEST_CASE("MetaImage errors name the file and the problem", "[volume][metaimage]") {
    const ScratchDir dir("mhd_errors");
    auto fails = [&](const std::string& name, const std::string& text, const std::string& what) {
        INFO(name);
        CHECK_THROWS_WITH(readMetaImage(dir.write(name, text)), Contains(name) && Contains(what));
    };
    const std::string dims = "NDims = 3\nDimSize = 2 2 2\n";
    fails("type.mha", dims + "ElementType = MET_LONG_LONG\nElementDataFile = LOCAL\n", "unsupported ElementType");
    fails("short.mha", dims + "ElementType = MET_SHORT\nElementDataFile = LOCAL\n" + std::string(15, 'x'), "truncated");
    fails("nodims.mha", "NDims = 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", "'DimSize'");
    fails("ndims.mha", "NDims = 4\nDimSize = 2 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", "NDims 4");
    fails("chan.mha", dims + "ElementNumberOfChannels = 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
          "ElementNumberOfChannels");
    fails("msb.mha", dims + "ElementByteOrderMSB = maybe\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
          "ElementByteOrderMSB");
    fails("nodata.mhd", dims + "ElementType = MET_UCHAR\nElementDataFile = absent.raw\n", "absent.raw");
    fails("line.mhd", dims + "ElementType MET_UCHAR\n", "malformed header line");
}

#include <catch2/catch.hpp>

#include "core/error.h"
#include "test_volumes.h"
#include "volume/inr_reader.h"
#include "volume/metaimage_reader.h"
#include "volume/nrrd_reader.h"
#include "volume/raw_reader.h"
#include "volume/volume_limits.h"

using namespace likeness;
using namespace likeness::volume;
using Catch::Matchers::Contains;
using likeness::testing::AddressSpaceLimit;
using likeness::testing::inrHeader;
using likeness::testing::ScratchDir;

namespace {

// Reads `file` with `read` under a 512 MiB address-space cap and expects an Error naming it and `what`.
template <typename Read>
void refused(Read read, const std::string& file, const std::string& what) {
    INFO(file);
    const AddressSpaceLimit cap(std::size_t(512) << 20);
    CHECK_THROWS_WITH(read(file), Contains(file) && Contains(what));
}

}  // namespace

TEST_CASE("the volume size limit is one check with a documented bound", "[volume][limits]") {
    CHECK_NOTHROW(checkVolumeSize(Vec3i(1024, 1024, 2048), "v"));
    CHECK_THROWS_WITH(checkVolumeSize(Vec3i(1024, 1024, 2049), "v.nrrd"),
                      Contains("v.nrrd") && Contains("implausibly large"));
    CHECK_THROWS_WITH(checkVolumeSize(Vec3i(65535, 65535, 65535), "v"), Contains("implausibly large"));
    CHECK_THROWS_WITH(checkVolumeSize(Vec3i(4, 0, 4), "v"), Contains("not positive"));
    CHECK_THROWS_WITH(checkVolumeSize(Vec3i(4, -3, 4), "v"), Contains("not positive"));
    CHECK(checkedVoxelCount(Vec3i(2, 3, 4), "v") == 24);
}

TEST_CASE("every reader refuses an implausibly large volume before allocating it", "[volume][limits]") {
    const ScratchDir dir("limits_size");
    const std::string nrrd = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 65535 65535 1\nencoding: raw\n";
    refused(readNrrd, dir.write("single.nrrd", nrrd + "\n" + std::string(64, 'x')), "implausibly large");
    dir.write("data.raw", std::string(64, 'x'));
    refused(readNrrd, dir.write("detached.nhdr", nrrd + "data file: data.raw\n"), "implausibly large");
    refused(readMetaImage,
            dir.write("local.mha",
                      "NDims = 3\nDimSize = 65535 65535 1\nElementType = MET_UCHAR\n"
                      "ElementDataFile = LOCAL\n" +
                          std::string(64, 'x')),
            "implausibly large");
    refused(readInr,
            dir.write("big.inr", inrHeader("XDIM=65535\nYDIM=65535\nZDIM=1\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n") +
                                     std::string(64, 'x')),
            "implausibly large");
    RawOptions o;
    o.dims = Vec3i(65535, 65535, 1);
    o.type = VoxelType::UInt8;
    refused([&](const std::string& f) { return readRaw(f, o); }, dir.file("data.raw"), "implausibly large");
    // Sizes whose product overflows 64 bits.
    refused(readNrrd,
            dir.write("overflow.nrrd",
                      "NRRD0004\ntype: double\ndimension: 3\nsizes: 9999999 9999999 9999999\n"
                      "encoding: raw\nendian: little\n\n"),
            "implausibly large");
}

TEST_CASE("zero, negative and fractional sizes are refused by every reader", "[volume][limits]") {
    const ScratchDir dir("limits_sizes");
    const std::string tail = "encoding: raw\n\n" + std::string(64, 'x');
    for (const std::string sizes : {"0 2 2", "-1 2 2", "2 2.5 2", "2 2 1e300"})
        refused(readNrrd, dir.write("s.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: " + sizes + "\n" + tail),
                "sizes");
    for (const std::string sizes : {"0 2 2", "-1 2 2", "2 2 -4000000000"})
        refused(readMetaImage,
                dir.write("s.mha", "NDims = 3\nDimSize = " + sizes +
                                       "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + std::string(64, 'x')),
                "DimSize");
    refused(readInr, dir.write("z.inr", inrHeader("XDIM=0\nYDIM=2\nZDIM=2\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n")),
            "XDIM");
}

TEST_CASE("spacing, origin and directions must be finite and plausible", "[volume][limits]") {
    const ScratchDir dir("limits_geometry");
    const std::string head = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n";
    const std::string data = "\n\n" + std::string(8, 'x');
    refused(readNrrd, dir.write("huge.nrrd", head + "spacings: 1e300 1 1" + data), "spacings");
    refused(readNrrd, dir.write("nan.nrrd", head + "spacings: 1 nan 1" + data), "spacings");
    refused(readNrrd, dir.write("wide.nrrd", head + "spacings: 1 1 101" + data), "outside (0, 100] mm");
    refused(readNrrd, dir.write("dir.nrrd", head + "space directions: (1e300,0,0) (0,1,0) (0,0,1)" + data),
            "space directions");
    refused(readNrrd, dir.write("flat.nrrd", head + "space directions: (1,0,0) (2,0,0) (0,0,1)" + data),
            "space directions");
    refused(readNrrd, dir.write("origin.nrrd", head + "space origin: (1e300,0,0)" + data), "space origin");
    refused(readNrrd, dir.write("inf.nrrd", head + "space origin: (0,inf,0)" + data), "space origin");
    const std::string mha = "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n";
    const std::string local = "ElementDataFile = LOCAL\n" + std::string(8, 'x');
    refused(readMetaImage, dir.write("huge.mha", mha + "ElementSpacing = 1 1e300 1\n" + local), "ElementSpacing");
    refused(readMetaImage, dir.write("origin.mha", mha + "Offset = 0 0 1e300\n" + local), "Offset");
    refused(readMetaImage, dir.write("flat.mha", mha + "TransformMatrix = 1 0 0 1 0 0 0 0 1\n" + local),
            "TransformMatrix");
    const std::string inr = "XDIM=2\nYDIM=2\nZDIM=2\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n";
    refused(readInr, dir.write("huge.inr", inrHeader(inr + "VX=1e300\n") + std::string(8, 'x')), "VX");
    refused(readInr, dir.write("origin.inr", inrHeader(inr + "ZO=-1e300\n") + std::string(8, 'x')), "ZO");
    RawOptions o;
    o.dims = Vec3i(2, 2, 2);
    o.type = VoxelType::UInt8;
    o.spacing = Vec3(1, 1, 1e300);
    refused([&](const std::string& f) { return readRaw(f, o); }, dir.write("v.raw", std::string(8, 'x')), "spacing");
}

TEST_CASE("huge byte and line skips are refused without reading past the file", "[volume][limits]") {
    const ScratchDir dir("limits_skip");
    const std::string head = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n";
    dir.write("v.raw", "a line\n" + std::string(8, 'x'));
    refused(readNrrd, dir.write("byte.nhdr", head + "byte skip: 9223372036854775807\ndata file: v.raw\n"),
            "runs past the end");
    refused(readNrrd, dir.write("wrap.nhdr", head + "byte skip: 18446744073709551615\ndata file: v.raw\n"),
            "not an integer");
    refused(readNrrd, dir.write("lines.nhdr", head + "line skip: 9223372036854775807\ndata file: v.raw\n"),
            "fewer lines");
    refused(readNrrd, dir.write("zero.nhdr", head + "line skip: 1\ndata file: /dev/zero\n"), "line skip");
    refused(readNrrd, dir.write("attached.nrrd", head + "byte skip: 4611686018427387904\n\n" + std::string(8, 'x')),
            "runs past the end");
    const std::string mha = "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n";
    refused(readMetaImage, dir.write("skip.mhd", mha + "HeaderSize = 9223372036854775807\nElementDataFile = v.raw\n"),
            "HeaderSize of 9223372036854775807 bytes runs past the end");
    RawOptions o;
    o.dims = Vec3i(2, 2, 2);
    o.type = VoxelType::UInt8;
    o.headerBytes = std::size_t(1) << 62;
    refused([&](const std::string& f) { return readRaw(f, o); }, dir.file("v.raw"), "runs past the end");
}

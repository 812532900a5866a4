#include <catch2/catch.hpp>

#include <filesystem>

#include "core/error.h"
#include "test_volumes.h"
#include "volume/inr_reader.h"
#include "volume/metaimage_reader.h"
#include "volume/nrrd_reader.h"
#include "volume/raw_reader.h"

using namespace likeness;
using namespace likeness::volume;
using Catch::Matchers::Contains;
using likeness::testing::AddressSpaceLimit;
using likeness::testing::gzipZeros;
using likeness::testing::inrHeader;
using likeness::testing::ScratchDir;

// Each read runs under a 512 MiB address-space cap: reading a whole device, a sparse file or an
// inflated stream fails fast with std::bad_alloc instead of eating memory.
namespace {

constexpr std::size_t kCap = std::size_t(512) << 20;
const std::string kHead = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: little\n";
const std::string kMhdHead = "NDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n";

bool allZero(const Volume& v) {
    for (float x : v.voxels())
        if (x != 0.0f) return false;
    return true;
}

}  // namespace

TEST_CASE("a data file that is a device is read only as far as the header needs", "[volume][data]") {
    const ScratchDir dir("data_device");
    const AddressSpaceLimit cap(kCap);
    const Volume v = readNrrd(dir.write("zero.nhdr", kHead + "encoding: raw\ndata file: /dev/zero\n"));
    CHECK(v.dims() == Vec3i(4, 3, 2));
    CHECK(allZero(v));
    CHECK(allZero(readNrrd(dir.write("skip.nhdr", kHead + "encoding: raw\nbyte skip: 1000\ndata file: /dev/zero\n"))));
    CHECK(allZero(readMetaImage(dir.write("zero.mhd", kMhdHead + "ElementDataFile = /dev/zero\n"))));
    RawOptions o;
    o.dims = Vec3i(4, 3, 2);
    CHECK(allZero(readRaw("/dev/zero", o)));
    CHECK_THROWS_WITH(readNrrd(dir.write("ascii.nhdr", kHead + "encoding: ascii\ndata file: /dev/zero\n")),
                      Contains("/dev/zero") && Contains("value 0 '????????????????????' is not a number"));
    CHECK_THROWS_WITH(readNrrd(dir.write("tail.nhdr", kHead + "encoding: raw\nbyte skip: -1\ndata file: /dev/zero\n")),
                      Contains("/dev/zero") && Contains("regular file"));
}

TEST_CASE("a sparse 20 GB data file is checked by size and read only as far as the header needs", "[volume][data]") {
    const ScratchDir dir("data_sparse");
    const std::string big = dir.write("big.raw", "");
    std::filesystem::resize_file(big, 20'000'000'000ull);  // sparse: no disk blocks
    const AddressSpaceLimit cap(kCap);
    CHECK(allZero(readNrrd(dir.write("big.nhdr", kHead + "encoding: raw\ndata file: big.raw\n"))));
    CHECK(allZero(readNrrd(dir.write("tail.nhdr", kHead + "encoding: raw\nbyte skip: -1\ndata file: big.raw\n"))));
    CHECK(allZero(readMetaImage(dir.write("big.mhd", kMhdHead + "ElementDataFile = big.raw\n"))));
}

TEST_CASE("a data file smaller than the header needs is refused naming both sizes", "[volume][data]") {
    const ScratchDir dir("data_short");
    dir.write("short.raw", std::string(47, 'x'));
    CHECK_THROWS_WITH(readNrrd(dir.write("a.nhdr", kHead + "encoding: raw\ndata file: short.raw\n")),
                      Contains("a.nhdr") && Contains("short.raw") && Contains("48 bytes needed, 47 present"));
    CHECK_THROWS_WITH(readNrrd(dir.write("b.nhdr", kHead + "encoding: raw\nbyte skip: 2\ndata file: short.raw\n")),
                      Contains("48 bytes needed after 2 skipped, 45 present"));
    CHECK_THROWS_WITH(readMetaImage(dir.write("c.mhd", kMhdHead + "ElementDataFile = short.raw\n")),
                      Contains("c.mhd") && Contains("short.raw") && Contains("48 bytes needed, 47 present"));
    CHECK_THROWS_WITH(readMetaImage(dir.write("d.mha", kMhdHead + "ElementDataFile = LOCAL\n" + std::string(40, 'x'))),
                      Contains("d.mha") && Contains("48 bytes needed") && Contains("40 present"));
}

TEST_CASE("a data file with trailing bytes is read (with a warning) as far as the header needs", "[volume][data]") {
    const ScratchDir dir("data_long");
    dir.write("long.raw", std::string(48, '\0') + "trailing");
    CHECK(allZero(readNrrd(dir.write("a.nhdr", kHead + "encoding: raw\ndata file: long.raw\n"))));
    CHECK(allZero(readMetaImage(dir.write("b.mhd", kMhdHead + "ElementDataFile = long.raw\n"))));
}

TEST_CASE("a gzip stream is inflated only as far as the header needs", "[volume][data][gzip]") {
    const ScratchDir dir("data_gzip");
    // 128 MiB of zeros in about 600 KB, read under a 64 MiB cap: a stream holding far more than the
    // 48 bytes declared, which fails fast if inflated whole.
    const std::string bomb = gzipZeros(std::size_t(1) << 27);
    const AddressSpaceLimit cap(std::size_t(1) << 26);
    CHECK(allZero(readNrrd(dir.write("bomb.nrrd", kHead + "encoding: gzip\n\n" + bomb))));
    CHECK(allZero(readNrrd(dir.write("skip.nrrd", kHead + "encoding: gzip\nbyte skip: 100000\n\n" + bomb))));
    CHECK(allZero(
        readMetaImage(dir.write("bomb.mha", kMhdHead + "CompressedData = True\nElementDataFile = LOCAL\n" + bomb))));
    const std::string inr = inrHeader("XDIM=4\nYDIM=3\nZDIM=2\nTYPE=signed fixed\nPIXSIZE=16 bits\nCPU=pc\n");
    CHECK(allZero(readInr(dir.write("bomb.inr.gz", gzipZeros(0, inr + std::string(std::size_t(1) << 20, '\0'))))));
    CHECK(allZero(readInr(dir.write("exact.inr.gz", gzipZeros(0, inr + std::string(48, '\0'))))));
}

TEST_CASE("a gzip stream holding less than the header needs is refused naming both sizes", "[volume][data][gzip]") {
    const ScratchDir dir("data_gzip_short");
    CHECK_THROWS_WITH(readNrrd(dir.write("short.nrrd", kHead + "encoding: gzip\n\n" + gzipZeros(40))),
                      Contains("short.nrrd") && Contains("gzip data holds 40 bytes, 48 needed"));
    CHECK_THROWS_WITH(readNrrd(dir.write("skip.nrrd", kHead + "encoding: gzip\nbyte skip: 1000\n\n" + gzipZeros(40))),
                      Contains("skip.nrrd") && Contains("fewer than the 1000 bytes to skip"));
    const std::string cut = gzipZeros(4000).substr(0, 20);
    CHECK_THROWS_WITH(readNrrd(dir.write("cut.nrrd", kHead + "encoding: gzip\n\n" + cut)),
                      Contains("cut.nrrd") && Contains("gzip"));
}

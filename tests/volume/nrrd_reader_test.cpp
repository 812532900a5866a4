#include <catch2/catch.hpp>

#include <algorithm>

#include "core/error.h"
#include "shared_data.h"
#include "test_volumes.h"
#include "volume/gzip_decompress.h"
#include "volume/nrrd_reader.h"

using namespace likeness;
using namespace likeness::volume;
using Catch::Matchers::Contains;
using likeness::testing::int16Bytes;
using likeness::testing::ScratchDir;

namespace {

std::vector<int> ramp(int n, int scale = 1, int shift = 0) {
    std::vector<int> v;
    for (int q = 0; q < n; ++q) v.push_back(q * scale + shift);
    return v;
}

}  // namespace

TEST_CASE("attached NRRD with space directions and origin", "[volume][nrrd]") {
    const ScratchDir dir("nrrd_attached");
    const std::string header =
        "NRRD0004\n# a comment\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: 3 2 2\n"
        "space directions: (0,0.5,0) (-0.5,0,0) (0,0,2)\nspace origin: (10, 20, -30)\nendian: big\n"
        "encoding: raw\nkey:=value\n\n";
    const Volume v = readNrrd(dir.write("a.nrrd", header + int16Bytes(ramp(12, -100, 50), true)));
    REQUIRE(v.dims() == Vec3i(3, 2, 2));
    CHECK((v.spacing() - Vec3(0.5, 0.5, 2.0)).norm() < 1e-12);
    CHECK((v.origin() - Vec3(10, 20, -30)).norm() < 1e-12);
    CHECK((v.indexToWorld(Vec3(1, 1, 1)) - Vec3(9.5, 20.5, -28)).norm() < 1e-12);
    CHECK(v.at(0, 0, 0) == 50.0f);
    CHECK(v.at(2, 1, 1) == 50.0f - 1100.0f);
}

TEST_CASE("detached NRRD: a single file, a LIST and a numbered slice pattern", "[volume][nrrd]") {
    const ScratchDir dir("nrrd_detached");
    const std::vector<int> values = ramp(24, 7, -80);
    const std::string head =
        "NRRD0004\ntype: int16\ndimension: 3\nsizes: 4 3 2\nspacings: 1 1 2.5\nendian: little\n"
        "encoding: raw\n";
    auto check = [&](const Volume& v) {
        REQUIRE(v.dims() == Vec3i(4, 3, 2));
        CHECK(v.spacing() == Vec3(1, 1, 2.5));
        for (int q = 0; q < 24; ++q) CHECK(v.voxels()[q] == static_cast<float>(values[q]));
    };
    const std::string all = int16Bytes(values, false);
    dir.write("all.raw", "skip\nme\n" + all);
    check(readNrrd(dir.write("one.nhdr", head + "line skip: 2\ndata file: all.raw\n")));
    check(readNrrd(dir.write("tail.nhdr", head + "byte skip: -1\ndata file: all.raw\n")));
    dir.write("s001.raw", all.substr(0, 24));
    dir.write("s002.raw", all.substr(24));
    check(readNrrd(dir.write("list.nhdr", head + "data file: LIST\ns001.raw\ns002.raw\n")));
    check(readNrrd(dir.write("pattern.nhdr", head + "data file: s%03d.raw 1 2 1\n")));
    check(readNrrd(dir.write("pattern2.nhdr", head + "data file: s%03d.raw 1 2 1 2\n")));
    dir.write("r2.raw", all.substr(0, 24));  // descending numbers: slice 0 in file 2
    dir.write("r1.raw", all.substr(24));
    check(readNrrd(dir.write("desc.nhdr", head + "data file: r%d.raw 2 1 -1\n")));
    CHECK_THROWS_WITH(readNrrd(dir.write("gap.nhdr", head + "data file: s%03d.raw 1 3 1\n")),
                      Contains("gap.nhdr") && Contains("3 files"));
    CHECK_THROWS_WITH(readNrrd(dir.write("missing.nhdr", head + "data file: s%03d.raw 2 3 1\n")), Contains("s003.raw"));
    dir.write("s002.raw", all.substr(24, 23));
    CHECK_THROWS_WITH(readNrrd(dir.file("pattern.nhdr")), Contains("s002.raw") && Contains("truncated"));
}

TEST_CASE("NRRD types, ascii and gzip encodings", "[volume][nrrd]") {
    const ScratchDir dir("nrrd_types");
    const float f[2] = {1.5f, -3.25f};
    const std::string floats(reinterpret_cast<const char*>(f), 8);
    Volume v = readNrrd(dir.write("f.nrrd",
                                  "NRRD0005\ntype: float\ndimension: 3\nsizes: 2 1 1\nendian: little\n"
                                  "encoding: raw\n\n" +
                                      floats));
    CHECK(v.at(1, 0, 0) == -3.25f);
    v = readNrrd(dir.write("u8.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 1 1\nencoding: raw\n\n\xfe\x01"));
    CHECK(v.at(0, 0, 0) == 254.0f);
    v = readNrrd(dir.write("txt.nrrd",
                           "NRRD0004\ntype: double\ndimension: 3\nsizes: 2 2 1\nencoding: ascii\n\n"
                           "1 2.5\n-3 4e2\n"));
    CHECK(v.at(1, 1, 0) == 400.0f);
    CHECK(v.at(0, 1, 0) == -3.0f);
    v = readNrrd(
        dir.write("slice.nrrd", "NRRD0004\ntype: int8\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n\x01\x02\xff\x04"));
    CHECK(v.dims() == Vec3i(2, 2, 1));
    CHECK(v.at(0, 1, 0) == -1.0f);

    const unsigned char gz[] = {0x1f, 0x8b, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x03, 0x63, 0x64, 0x62, 0x66,
                                0x61, 0x65, 0x63, 0xe7, 0x00, 0x00, 0xc5, 0x88, 0xca, 0x3f, 0x08, 0x00, 0x00, 0x00};
    const std::string gzHeader = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: gzip\n\n";
    const std::string gzPath =
        dir.write("gz.nrrd", gzHeader + std::string(reinterpret_cast<const char*>(gz), sizeof gz));
    if (gzipAvailable()) {
        v = readNrrd(gzPath);
        for (int q = 0; q < 8; ++q) CHECK(v.voxels()[q] == static_cast<float>(q + 1));
        const std::string cut = gzHeader + std::string(reinterpret_cast<const char*>(gz), 12);
        CHECK_THROWS_WITH(readNrrd(dir.write("gzcut.nrrd", cut)), Contains("gzcut.nrrd") && Contains("gzip"));
    } else {
        CHECK_THROWS_WITH(readNrrd(gzPath), Contains("unsupported encoding"));
    }
}

TEST_CASE("NRRD header errors name the file and the problem", "[volume][nrrd]") {
    const ScratchDir dir("nrrd_errors");
    const std::string ok = "type: short\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n";
    auto fails = [&](const std::string& name, const std::string& text, const std::string& what) {
        INFO(name);
        CHECK_THROWS_WITH(readNrrd(dir.write(name, text)), Contains(name) && Contains(what));
    };
    fails("magic.nrrd", "P5\n2 2\n", "not a NRRD");
    fails("type.nrrd", "NRRD0004\ntype: int64\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n",
          "unsupported type 'int64'");
    fails("block.nrrd", "NRRD0004\ntype: block\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n", "unsupported type");
    fails("enc.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: bzip2\n\n",
          "unsupported encoding 'bzip2'");
    fails("dim.nrrd", "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1 2 2 2\nencoding: raw\n\n", "dimension 4");
    fails("sizes.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2\nencoding: raw\n\n", "sizes: expected 3");
    fails("nosizes.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nencoding: raw\n\n", "'sizes'");
    fails("endian.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n", "'endian'");
    fails("short.nrrd", "NRRD0004\n" + ok + "\n" + std::string(15, 'x'), "truncated");
    fails("spacing.nrrd", "NRRD0004\n" + ok + "spacings: 1 -1 1\n\n" + std::string(16, 'x'), "spacings");
    fails("line.nrrd", "NRRD0004\n" + ok + "sizes 2 2 2\n\n", "malformed header line");
    fails("nofile.nhdr", "NRRD0004\n" + ok + "data file: nowhere.raw\n", "nowhere.raw");
    fails("pattern.nhdr", "NRRD0004\n" + ok + "data file: s%s.raw 1 2 1\n", "%d");
    // A width of 20 digits overflowed the parser's int (found by mha_fuzz under UBSan).
    fails("width.nhdr", "NRRD0004\n" + ok + "data file: s%6744073709551615d.raw 1 2 1\n", "only %d");
}

TEST_CASE("the shared CThead and headsq NRRD headers read in place", "[volume][nrrd][shared]") {
    const std::string data = likeness::testing::sharedDataRoot().string();
    const Volume ct = readNrrd(data + "/cthead/CThead.nhdr");
    CHECK(ct.dims() == Vec3i(256, 256, 113));
    CHECK(ct.spacing() == Vec3(1, 1, 2));
    const auto [ctMin, ctMax] = std::minmax_element(ct.voxels().begin(), ct.voxels().end());
    CHECK(*ctMin == 0.0f);  // README: values 0..3272 (big-endian int16)
    CHECK(*ctMax == 3272.0f);
    const Volume hq = readNrrd(data + "/headsq/quarter.nhdr");
    CHECK(hq.dims() == Vec3i(64, 64, 93));
    CHECK((hq.spacing() - Vec3(3.2, 3.2, 1.5)).norm() < 1e-12);
    const auto [hqMin, hqMax] = std::minmax_element(hq.voxels().begin(), hq.voxels().end());
    CHECK(*hqMin == 0.0f);  // README: values 0..3926
    CHECK(*hqMax == 3926.0f);
}

TEST_CASE("a NRRD slice pattern's file count is checked against sizes before the list is built", "[volume][nrrd]") {
    const ScratchDir dir("nrrd_pattern_count");
    const std::string head = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: little\nencoding: raw\n";
    // 150000 names fit in memory: this count shows that the limit is checked at all.
    REQUIRE_THROWS_WITH(readNrrd(dir.write("many.nhdr", head + "data file: quarter.%d 1 150000 1\n")),
                        Contains("many.nhdr") && Contains("150000 files, more than 100000"));
    CHECK_THROWS_WITH(readNrrd(dir.write("huge.nhdr", head + "data file: quarter.%d 1 2000000000 1\n")),
                      Contains("huge.nhdr") && Contains("2000000000 files"));
    CHECK_THROWS_WITH(readNrrd(dir.write("three.nhdr", head + "data file: quarter.%d 1 3 1\n")),
                      Contains("3 files of 12 voxels do not make the 24 voxels"));
}

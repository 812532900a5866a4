#include <catch2/catch.hpp>

#include "core/error.h"
#include "test_volumes.h"
#include "volume/raw_reader.h"

using namespace likeness;
using namespace likeness::volume;
using Catch::Matchers::Contains;

TEST_CASE("raw files decode every type and byte order after a header", "[volume][raw]") {
    const likeness::testing::ScratchDir dir("raw");
    RawOptions o;
    o.dims = Vec3i(3, 2, 2);
    o.spacing = Vec3(0.5, 0.5, 2.0);
    o.headerBytes = 5;
    std::vector<int> values;
    for (int q = 0; q < 12; ++q) values.push_back(q * 300 - 1500);
    for (bool big : {false, true}) {
        o.endian = big ? Endian::Big : Endian::Little;
        const std::string path = dir.write("v.raw", "HEAD!" + likeness::testing::int16Bytes(values, big) + "extra");
        const Volume v = readRaw(path, o);
        REQUIRE(v.dims() == Vec3i(3, 2, 2));
        CHECK(v.spacing() == Vec3(0.5, 0.5, 2.0));
        CHECK(v.at(0, 0, 0) == -1500.0f);
        CHECK(v.at(2, 1, 1) == 11 * 300 - 1500.0f);
        CHECK(v.at(1, 0, 1) == 7 * 300 - 1500.0f);
    }
    struct TypeCase {
        VoxelType type;
        std::string bytes;  // little-endian encoding of the value 2 followed by the type's minimum-ish value
        float second;
    };
    const float one = 1.5f;
    std::string f32(reinterpret_cast<const char*>(&one), 4);
    const double minusTwo = -2.25;
    std::string f64(reinterpret_cast<const char*>(&minusTwo), 8);
    for (const TypeCase& t : {TypeCase{VoxelType::Int8, std::string("\x02\xff", 2), -1.0f},
                              TypeCase{VoxelType::UInt8, std::string("\x02\xff", 2), 255.0f},
                              TypeCase{VoxelType::UInt16, std::string("\x02\x00\xff\xff", 4), 65535.0f},
                              TypeCase{VoxelType::Int32, std::string("\x02\0\0\0\xfe\xff\xff\xff", 8), -2.0f},
                              TypeCase{VoxelType::UInt32, std::string("\x02\0\0\0\0\0\0\x80", 8), 2147483648.0f},
                              TypeCase{VoxelType::Float32, std::string("\0\0\0\x40", 4) + f32, 1.5f},
                              TypeCase{VoxelType::Float64, std::string("\0\0\0\0\0\0\0\x40", 8) + f64, -2.25f}}) {
        RawOptions r;
        r.dims = Vec3i(2, 1, 1);
        r.type = t.type;
        const Volume v = readRaw(dir.write("t.raw", t.bytes), r);
        INFO(voxelTypeName(t.type));
        CHECK(v.at(0, 0, 0) == 2.0f);
        CHECK(v.at(1, 0, 0) == t.second);
    }
}

TEST_CASE("raw reading reports truncated files and bad layouts with the path", "[volume][raw]") {
    const likeness::testing::ScratchDir dir("rawerr");
    RawOptions o;
    o.dims = Vec3i(4, 4, 4);
    const std::string path = dir.write("short.raw", std::string(127, '\0'));
    CHECK_THROWS_WITH(readRaw(path, o), Contains("short.raw") && Contains("truncated"));
    o.dims = Vec3i(0, 4, 4);
    CHECK_THROWS_WITH(readRaw(path, o), Contains("not positive"));
    o.dims = Vec3i(2, 2, 2);
    o.spacing = Vec3(1, 0, 1);
    CHECK_THROWS_WITH(readRaw(path, o), Contains("spacing"));
    o.spacing = Vec3::Ones();
    CHECK_THROWS_WITH(readRaw(dir.file("missing.raw"), o), Contains("missing.raw"));
}

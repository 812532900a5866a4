#include "volume/voxel_type.h"

#include <bit>
#include <cassert>
#include <cstring>

namespace likeness::volume {
namespace {

template <typename T>
void decodeAs(const unsigned char* bytes, std::size_t count, bool swap, float* out) {
    constexpr std::size_t n = sizeof(T);
    unsigned char buffer[n];
    for (std::size_t i = 0; i < count; ++i) {
        const unsigned char* src = bytes + i * n;
        if (swap) {
            for (std::size_t b = 0; b < n; ++b) buffer[b] = src[n - 1 - b];
            src = buffer;
        }
        T value;
        std::memcpy(&value, src, n);
        out[i] = static_cast<float>(value);
    }
}

}  // namespace

std::size_t voxelSize(VoxelType type) {
    switch (type) {
        case VoxelType::Int8:
        case VoxelType::UInt8:
            return 1;
        case VoxelType::Int16:
        case VoxelType::UInt16:
            return 2;
        case VoxelType::Int32:
        case VoxelType::UInt32:
        case VoxelType::Float32:
            return 4;
        case VoxelType::Float64:
            return 8;
    }
    assert(false);
    return 1;
}

std::string voxelTypeName(VoxelType type) {
    switch (type) {
        case VoxelType::Int8:
            return "int8";
        case VoxelType::UInt8:
            return "uint8";
        case VoxelType::Int16:
            return "int16";
        case VoxelType::UInt16:
            return "uint16";
        case VoxelType::Int32:
            return "int32";
        case VoxelType::UInt32:
            return "uint32";
        case VoxelType::Float32:
            return "float32";
        case VoxelType::Float64:
            return "float64";
    }
    return "unknown";
}

Endian nativeEndian() {
    return std::endian::native == std::endian::big ? Endian::Big : Endian::Little;
}

void decodeVoxels(const unsigned char* bytes, std::size_t count, VoxelType type, Endian endian, float* out) {
    const bool swap = endian != nativeEndian();
    switch (type) {
        case VoxelType::Int8:
            decodeAs<std::int8_t>(bytes, count, false, out);
            break;
        case VoxelType::UInt8:
            decodeAs<std::uint8_t>(bytes, count, false, out);
            break;
        case VoxelType::Int16:
            decodeAs<std::int16_t>(bytes, count, swap, out);
            break;
        case VoxelType::UInt16:
            decodeAs<std::uint16_t>(bytes, count, swap, out);
            break;
        case VoxelType::Int32:
            decodeAs<std::int32_t>(bytes, count, swap, out);
            break;
        case VoxelType::UInt32:
            decodeAs<std::uint32_t>(bytes, count, swap, out);
            break;
        case VoxelType::Float32:
            decodeAs<float>(bytes, count, swap, out);
            break;
        case VoxelType::Float64:
            decodeAs<double>(bytes, count, swap, out);
            break;
    }
}

}  // namespace likeness::volume

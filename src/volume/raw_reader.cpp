#include "volume/raw_reader.h"

#include <cmath>
#include <fstream>

#include "core/error.h"

namespace likeness::volume {
namespace {

void checkLayout(const RawOptions& options, const std::string& file) {
    if (options.dims.minCoeff() <= 0)
        throwFileError(file, "volume size " + std::to_string(options.dims.x()) + "x" +
                                 std::to_string(options.dims.y()) + "x" + std::to_string(options.dims.z()) +
                                 " is not positive");
    if (!(options.spacing.minCoeff() > 0.0)) throwFileError(file, "voxel spacing must be positive");
    if (!std::isfinite(options.direction.determinant()) || std::abs(options.direction.determinant()) < 1e-9)
        throwFileError(file, "axis directions are degenerate");
    const double voxels = static_cast<double>(options.dims.x()) * options.dims.y() * options.dims.z();
    if (voxels * voxelSize(options.type) > 1ull << 40)
        throwFileError(file, "volume of " + std::to_string(voxels) + " voxels is implausibly large");
}

}  // namespace

Volume volumeFromBytes(const std::string& bytes, std::size_t offset, const RawOptions& options,
                       const std::string& file) {
    checkLayout(options, file);
    Volume volume(options.dims, options.spacing, options.origin, options.direction);
    const std::size_t needed = volume.voxelCount() * voxelSize(options.type);
    const std::size_t available = bytes.size() > offset ? bytes.size() - offset : 0;
    if (available < needed)
        throwFileError(file, "truncated voxel data: " + std::to_string(needed) + " bytes needed for " +
                                 std::to_string(options.dims.x()) + "x" + std::to_string(options.dims.y()) + "x" +
                                 std::to_string(options.dims.z()) + " " + voxelTypeName(options.type) + " voxels, " +
                                 std::to_string(available) + " present");
    decodeVoxels(reinterpret_cast<const unsigned char*>(bytes.data() + offset), volume.voxelCount(), options.type,
                 options.endian, volume.voxels().data());
    return volume;
}

Volume readRaw(const std::string& path, const RawOptions& options) {
    checkLayout(options, path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throwFileError(path, "cannot open for reading");
    const std::size_t needed =
        static_cast<std::size_t>(options.dims.x()) * options.dims.y() * options.dims.z() * voxelSize(options.type);
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::size_t>(in.tellg());
    if (size < options.headerBytes + needed)
        throwFileError(path, "truncated voxel data: " + std::to_string(options.headerBytes) + " header bytes + " +
                                 std::to_string(needed) + " data bytes needed, file has " + std::to_string(size));
    std::string bytes(needed, '\0');
    in.seekg(static_cast<std::streamoff>(options.headerBytes));
    in.read(bytes.data(), static_cast<std::streamsize>(needed));
    if (!in) throwFileError(path, "read failed");
    return volumeFromBytes(bytes, 0, options, path);
}

}  // namespace likeness::volume

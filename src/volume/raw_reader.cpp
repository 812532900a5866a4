#include "volume/raw_reader.h"

#include "core/error.h"
#include "volume/volume_limits.h"
#include "volume/voxel_data_file.h"

namespace likeness::volume {
namespace {

std::size_t checkLayout(const RawOptions& options, const std::string& file) {
    const std::size_t voxels = checkedVoxelCount(options.dims, file);
    for (int a = 0; a < 3; ++a) checkSpacing(options.spacing[a], file, "voxel spacing");
    checkOrigin(options.origin, file, "origin");
    checkDirections(options.direction, file, "axis directions");
    return voxels;
}

}  // namespace

Volume volumeFromBytes(const std::string& bytes, std::size_t offset, const RawOptions& options,
                       const std::string& file) {
    const std::size_t voxels = checkLayout(options, file);
    const std::size_t needed = voxels * voxelSize(options.type);
    const std::size_t available = bytes.size() > offset ? bytes.size() - offset : 0;
    if (available < needed)
        throwFileError(file, "truncated voxel data: " + std::to_string(needed) + " bytes needed for " +
                                 std::to_string(options.dims.x()) + "x" + std::to_string(options.dims.y()) + "x" +
                                 std::to_string(options.dims.z()) + " " + voxelTypeName(options.type) + " voxels, " +
                                 std::to_string(available) + " present");
    Volume volume(options.dims, options.spacing, options.origin, options.direction);
    decodeVoxels(reinterpret_cast<const unsigned char*>(bytes.data() + offset), volume.voxelCount(), options.type,
                 options.endian, volume.voxels().data());
    return volume;
}

Volume readRaw(const std::string& path, const RawOptions& options) {
    detail::VoxelDataLayout data;
    data.offset = options.headerBytes;
    data.offsetName = "header bytes";
    data.values = checkLayout(options, path);
    data.valueBytes = voxelSize(options.type);
    return volumeFromBytes(detail::readVoxelData(path, data), 0, options, path);
}

}  // namespace likeness::volume

#pragma once
// Headerless voxel files whose layout the caller knows, and the decoding step every reader ends in.

#include <cstddef>
#include <string>

#include "core/types.h"
#include "volume/volume.h"
#include "volume/voxel_type.h"

namespace likeness::volume {

// How a block of stored voxels is laid out: x fastest, then y, then z.
struct RawOptions {
    Vec3i dims = Vec3i::Zero();         // nx, ny, nz (> 0; must be set)
    VoxelType type = VoxelType::Int16;  // stored type
    Endian endian = Endian::Little;     // byte order of multi-byte types
    Vec3 spacing = Vec3::Ones();        // mm between voxel centres (> 0)
    Vec3 origin = Vec3::Zero();         // world position of voxel (0,0,0), mm
    Mat3 direction = Mat3::Identity();  // world directions of the i, j, k axes (columns)
    std::size_t headerBytes = 0;        // bytes skipped at the start of the file
};

// Reads dims.prod() voxels after `headerBytes`. Throws Error naming the file when it cannot be read,
// the options are invalid or beyond the limits of volume_limits.h, or the file is shorter than
// headerBytes + the voxel data; a longer file is read with a warning (its trailing bytes are ignored).
Volume readRaw(const std::string& path, const RawOptions& options);

// Decodes the voxels stored at bytes[offset...] into a Volume laid out by `options` (headerBytes is
// ignored). Throws Error naming `file`, before allocating the volume, when the layout is invalid or
// fewer bytes than needed remain.
Volume volumeFromBytes(const std::string& bytes, std::size_t offset, const RawOptions& options,
                       const std::string& file);

}  // namespace likeness::volume

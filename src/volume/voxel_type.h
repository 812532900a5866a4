#pragma once
// Stored voxel types and byte orders shared by the volume readers, and the one routine that turns
// stored bytes into the float voxels a Volume holds.

#include <cstddef>
#include <cstdint>
#include <string>

namespace likeness::volume {

enum class VoxelType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class Endian { Little, Big };

// Bytes per stored voxel (1, 2, 4 or 8).
std::size_t voxelSize(VoxelType type);
// Lower-case name for messages ("int16", "float32", ...).
std::string voxelTypeName(VoxelType type);
// The byte order of this machine.
Endian nativeEndian();

// Converts `count` stored voxels at `bytes` (count * voxelSize(type) bytes, any alignment) to float.
// int32/uint32/double values beyond float precision are rounded.
void decodeVoxels(const unsigned char* bytes, std::size_t count, VoxelType type, Endian endian, float* out);

}  // namespace likeness::volume

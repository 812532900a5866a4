#pragma once
// The limits every volume reader checks a header against before it allocates anything: the grid size
// and the geometry (spacing, origin, directions) a CT volume can plausibly have.

#include <cstddef>
#include <string>

#include "core/types.h"

namespace likeness::volume {

// At most 2^31 voxels (8 GiB of float voxels; a 1024 x 1024 x 2048 grid): larger headers are refused.
inline constexpr std::size_t kMaxVolumeVoxels = std::size_t(1) << 31;
// Voxel spacing is accepted in (0, kMaxSpacingMm] mm.
inline constexpr double kMaxSpacingMm = 100.0;
// Origin coordinates are accepted within ±kMaxOriginMm mm (10 m).
inline constexpr double kMaxOriginMm = 1e4;

// Throws Error naming `file` unless every axis of `dims` is positive and the grid holds at most
// kMaxVolumeVoxels voxels ("implausibly large"). No product can overflow.
void checkVolumeSize(const Vec3i& dims, const std::string& file);
// The voxel count of `dims` after checkVolumeSize.
std::size_t checkedVoxelCount(const Vec3i& dims, const std::string& file);
// Throws Error naming `file` and `field` unless the spacing (mm) is finite and in (0, kMaxSpacingMm].
void checkSpacing(double spacing, const std::string& file, const std::string& field);
// Throws Error naming `file` and `field` unless every coordinate (mm) is finite and within kMaxOriginMm.
void checkOrigin(const Vec3& origin, const std::string& file, const std::string& field);
// Throws Error naming `file` and `field` unless the axis directions (columns) are finite and span 3D.
void checkDirections(const Mat3& direction, const std::string& file, const std::string& field);

}  // namespace likeness::volume

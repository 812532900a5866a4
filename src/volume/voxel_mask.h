#pragma once
// Binary voxel masks for segmentation: thresholding, keeping the largest 26-connected component
// (the skull, without table, sheet or streak fragments), and blanking a volume outside a mask.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "volume/volume.h"

namespace likeness::volume {

// One byte per voxel of a grid with `dims`, same order as Volume::voxels() (1 = in the mask).
struct VoxelMask {
    Vec3i dims = Vec3i::Zero();
    std::vector<std::uint8_t> inside;

    std::size_t count() const;  // voxels in the mask
};

// Voxels with lower <= value <= upper.
VoxelMask thresholdMask(const Volume& volume, float lower, float upper = std::numeric_limits<float>::infinity());

// Clears every voxel outside the largest 26-connected component (ties: the first found in voxel
// order). Returns the size of that component (0 for an empty mask). Cost O(#voxels) (see labelComponents).
std::size_t keepLargestComponent(VoxelMask& mask);

// A copy of `volume` with every voxel outside `mask` set to `background`. Precondition: equal dims.
Volume applyMask(const Volume& volume, const VoxelMask& mask, float background);

}  // namespace likeness::volume

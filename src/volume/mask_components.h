#pragma once
// 26-connected components of a voxel mask, found on runs (maximal rows of inside voxels along i)
// rather than voxel by voxel: two runs in rows that touch in (j, k) belong together when their i
// ranges overlap or touch diagonally. Cost O(#voxels / 8) to find the runs plus O(#runs α) to join them.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "volume/voxel_mask.h"

namespace likeness::volume {

struct MaskComponents {
    struct Run {
        std::uint32_t row = 0;   // j + ny * k
        int begin = 0, end = 0;  // inside voxels i in [begin, end)
        int component = 0;       // index into sizes
    };
    std::vector<Run> runs;           // in voxel order
    std::vector<std::size_t> sizes;  // voxels per component; components numbered by their first voxel
};

// Labels the 26-connected components of `mask`.
MaskComponents labelComponents(const VoxelMask& mask);

// Clears the voxels of every component c with keep[c] == 0. Precondition: `components` labels `mask`.
void keepComponents(VoxelMask& mask, const MaskComponents& components, const std::vector<char>& keep);

// Voxels of `other` (same dims) that fall inside each component: e.g. a component's eroded core.
std::vector<std::size_t> countInComponents(const MaskComponents& components, const VoxelMask& other);

}  // namespace likeness::volume

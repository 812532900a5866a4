#include "volume/voxel_mask.h"

#include <algorithm>
#include <cassert>
#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/huge_pages.h"
#include "volume/mask_components.h"

namespace likeness::volume {

std::size_t VoxelMask::count() const {
    return static_cast<std::size_t>(std::count(inside.begin(), inside.end(), std::uint8_t{1}));
}

VoxelMask thresholdMask(const Volume& volume, float lower, float upper) {
    VoxelMask mask{volume.dims(), {}};
    resizeWithHugePages(mask.inside, volume.voxelCount());
    const std::vector<float>& f = volume.voxels();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, f.size(), 1 << 16), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t q = r.begin(); q != r.end(); ++q) mask.inside[q] = f[q] >= lower && f[q] <= upper;
    });
    return mask;
}

std::size_t keepLargestComponent(VoxelMask& mask) {
    const MaskComponents components = labelComponents(mask);
    if (components.sizes.empty()) return 0;
    // max_element returns the first maximum, and components are numbered in voxel order.
    const auto best = std::max_element(components.sizes.begin(), components.sizes.end()) - components.sizes.begin();
    std::vector<char> keep(components.sizes.size(), 0);
    keep[best] = 1;
    keepComponents(mask, components, keep);
    return components.sizes[best];
}

Volume applyMask(const Volume& volume, const VoxelMask& mask, float background) {
    assert(mask.dims == volume.dims());
    Volume out = volume;
    for (std::size_t q = 0; q < out.voxels().size(); ++q)
        if (!mask.inside[q]) out.voxels()[q] = background;
    return out;
}

}  // namespace likeness::volume

#include "volume/voxel_mask.h"

#include <algorithm>
#include <cassert>

namespace likeness::volume {

std::size_t VoxelMask::count() const {
    return static_cast<std::size_t>(std::count(inside.begin(), inside.end(), std::uint8_t{1}));
}

VoxelMask thresholdMask(const Volume& volume, float lower, float upper) {
    VoxelMask mask{volume.dims(), std::vector<std::uint8_t>(volume.voxelCount())};
    const std::vector<float>& f = volume.voxels();
    for (std::size_t q = 0; q < f.size(); ++q) mask.inside[q] = f[q] >= lower && f[q] <= upper;
    return mask;
}

std::size_t keepLargestComponent(VoxelMask& mask) {
    const int nx = mask.dims.x(), ny = mask.dims.y(), nz = mask.dims.z();
    const std::size_t n = mask.inside.size();
    std::vector<int> label(n, 0);  // 0 = unvisited, component number otherwise
    std::vector<std::size_t> stack;
    std::size_t bestSize = 0;
    int best = 0, next = 0;
    for (std::size_t seed = 0; seed < n; ++seed) {
        if (!mask.inside[seed] || label[seed]) continue;
        label[seed] = ++next;
        std::size_t size = 0;
        stack.push_back(seed);
        while (!stack.empty()) {
            const std::size_t q = stack.back();
            stack.pop_back();
            ++size;
            const int i = static_cast<int>(q % nx), j = static_cast<int>((q / nx) % ny),
                      k = static_cast<int>(q / nx / ny);
            for (int dk = -1; dk <= 1; ++dk)
                for (int dj = -1; dj <= 1; ++dj)
                    for (int di = -1; di <= 1; ++di) {
                        const int a = i + di, b = j + dj, c = k + dk;
                        if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
                        const std::size_t r = (static_cast<std::size_t>(c) * ny + b) * nx + a;
                        if (mask.inside[r] && !label[r]) {
                            label[r] = next;
                            stack.push_back(r);
                        }
                    }
        }
        if (size > bestSize) {
            bestSize = size;
            best = next;
        }
    }
    for (std::size_t q = 0; q < n; ++q) mask.inside[q] = mask.inside[q] && label[q] == best;
    return bestSize;
}

Volume applyMask(const Volume& volume, const VoxelMask& mask, float background) {
    assert(mask.dims == volume.dims());
    Volume out = volume;
    for (std::size_t q = 0; q < out.voxels().size(); ++q)
        if (!mask.inside[q]) out.voxels()[q] = background;
    return out;
}

}  // namespace likeness::volume

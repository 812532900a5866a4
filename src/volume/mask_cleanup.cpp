#include "volume/mask_cleanup.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "volume/mask_components.h"
#include "volume/mask_morphology.h"

namespace likeness::volume {
namespace {

// A half-resolution mask: coarse voxel (I, J, K) is inside iff all eight fine voxels (2I + {0,1}, ...)
// are (a partial block at the far border counts as outside).
VoxelMask coarseAll(const VoxelMask& m) {
    const Vec3i n = m.dims, c = m.dims / 2;
    VoxelMask out{c, std::vector<std::uint8_t>(static_cast<std::size_t>(c.prod()), 0)};
    tbb::parallel_for(0, c.z(), [&](int K) {
        for (int J = 0; J < c.y(); ++J) {
            const std::uint8_t* rows[4];
            for (int r = 0; r < 4; ++r)
                rows[r] = m.inside.data() + (static_cast<std::size_t>(2 * K + r / 2) * n.y() + 2 * J + r % 2) * n.x();
            std::uint8_t* o = out.inside.data() + (static_cast<std::size_t>(K) * c.y() + J) * c.x();
            for (int I = 0; I < c.x(); ++I) {
                std::uint8_t all = 1;
                for (const std::uint8_t* row : rows) all &= row[2 * I] & row[2 * I + 1];
                o[I] = all;
            }
        }
    });
    return out;
}

// Core voxels per component, the core being the erosion of `mask` by half-widths `w`. Where the
// erosion spans at least two voxels on every axis it runs on the half-resolution mask (an eighth of
// the work) with half the half-widths, each coarse core voxel counting for the component of its first
// fine voxel.
std::vector<std::size_t> coreSizes(const VoxelMask& mask, const MaskComponents& components, const Vec3i& w) {
    if (w.minCoeff() < 2) return countInComponents(components, erodeMask(mask, w));
    const VoxelMask core = erodeMask(coarseAll(mask), (w + Vec3i::Ones()) / 2);
    const Vec3i c = core.dims;
    const int ny = mask.dims.y();
    std::vector<std::size_t> counts(components.sizes.size(), 0);
    for (const MaskComponents::Run& run : components.runs) {
        const int j = static_cast<int>(run.row % ny), k = static_cast<int>(run.row / ny);
        if (j % 2 || k % 2 || j / 2 >= c.y() || k / 2 >= c.z()) continue;
        const std::uint8_t* line = core.inside.data() + (static_cast<std::size_t>(k / 2) * c.y() + j / 2) * c.x();
        const int I1 = std::min((run.end + 1) / 2, c.x());
        for (int I = (run.begin + 1) / 2; I < I1; ++I) counts[run.component] += line[I];
    }
    return counts;
}

}  // namespace

CleanupReport cleanBoneMask(VoxelMask& mask, const Vec3& spacing, const BoneCleanupOptions& options) {
    CleanupReport report;
    const MaskComponents components = labelComponents(mask);
    report.components = components.sizes.size();
    for (std::size_t size : components.sizes) report.voxelsBefore += size;
    if (components.sizes.empty()) return report;
    std::vector<std::size_t> core = components.sizes;
    const Vec3i w = cuboidHalfWidths(spacing, options.coreRadius);
    if (w.maxCoeff() > 0) core = coreSizes(mask, components, w);
    std::size_t largest = *std::max_element(core.begin(), core.end());
    if (largest == 0) {  // nothing is thick enough: fall back to whole sizes
        core = components.sizes;
        largest = *std::max_element(core.begin(), core.end());
    }
    std::vector<char> keep(core.size(), 0);
    for (std::size_t c = 0; c < core.size(); ++c) {
        keep[c] = core[c] > 0 && static_cast<double>(core[c]) >= options.minCoreShare * static_cast<double>(largest);
        report.kept += keep[c];
        report.voxelsAfter += keep[c] ? components.sizes[c] : 0;
    }
    keepComponents(mask, components, keep);
    return report;
}

CleanupReport cleanSkinMask(VoxelMask& mask, const Vec3& spacing, const SkinCleanupOptions& options) {
    CleanupReport report;
    report.voxelsBefore = mask.count();
    if (report.voxelsBefore == 0) return report;
    if (options.openingRadius > 0.0) {
        VoxelMask core = erodeBall(mask, spacing, options.openingRadius);
        const MaskComponents cores = labelComponents(core);
        report.components = cores.sizes.size();
        if (!cores.sizes.empty()) {
            const auto largest = std::max_element(cores.sizes.begin(), cores.sizes.end()) - cores.sizes.begin();
            std::vector<char> keep(cores.sizes.size(), 0);
            keep[largest] = 1;
            keepComponents(core, cores, keep);
            report.kept = 1;
            const VoxelMask reach = dilateBall(core, spacing, options.openingRadius + options.restoreMargin);
            for (std::size_t q = 0; q < mask.inside.size(); ++q) mask.inside[q] &= reach.inside[q];
        }
    }
    keepLargestComponent(mask);  // regrowth may pick up loose bits inside the reach
    if (options.fillHoles) report.filled += fillHoles(mask);
    if (options.fillSliceHoles) report.filled += fillSliceHoles(mask);
    report.voxelsAfter = mask.count();
    return report;
}

}  // namespace likeness::volume

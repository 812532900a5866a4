#include "volume/mask_cleanup.h"

#include <algorithm>

#include "volume/mask_components.h"
#include "volume/mask_morphology.h"

namespace likeness::volume {

CleanupReport cleanBoneMask(VoxelMask& mask, const Vec3& spacing, const BoneCleanupOptions& options) {
    CleanupReport report;
    const MaskComponents components = labelComponents(mask);
    report.components = components.sizes.size();
    for (std::size_t size : components.sizes) report.voxelsBefore += size;
    if (components.sizes.empty()) return report;
    std::vector<std::size_t> core = components.sizes;
    const Vec3i w = cuboidHalfWidths(spacing, options.coreRadius);
    if (w.maxCoeff() > 0) core = countInComponents(components, erodeMask(mask, w));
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

#include "volume/tissue_surface.h"

#include <algorithm>

#include "core/stopwatch.h"
#include "mesh/connected_components.h"
#include "mesh/decimate.h"
#include "mesh/taubin_smooth.h"
#include "volume/extract_isosurface.h"

namespace likeness::volume {
namespace {

template <class Clean>
TissueSurface extractTissue(const Volume& ct, const TissueSurfaceOptions& options, Clean clean) {
    TissueSurface out;
    Stopwatch clock;
    VoxelMask mask = thresholdMask(ct, static_cast<float>(options.threshold));
    out.timings.threshold = clock.elapsedMs();
    clock.restart();
    out.cleanup = clean(mask);
    out.timings.cleanup = clock.elapsedMs();
    clock.restart();
    if (out.cleanup.voxelsAfter > 0) {
        IsosurfaceOptions iso;
        iso.isoValue = options.threshold;
        iso.closeBorders = true;
        iso.mask = &mask;
        out.mesh = extractIsosurface(ct, iso);
        out.timings.isosurface = clock.elapsedMs();
        clock.restart();
        const mesh::Components pieces = mesh::connectedComponents(out.mesh);
        if (pieces.sizes.size() > 1)
            mesh::keepComponentsAbove(
                out.mesh, std::max<std::size_t>(1, static_cast<std::size_t>(options.minPieceShare *
                                                                            static_cast<double>(pieces.sizes[0]))));
        out.timings.pieces = clock.elapsedMs();
    }
    clock.restart();
    if (options.smoothIterations > 0 && !out.mesh.faces.empty()) {
        mesh::TaubinOptions t;
        t.iterations = options.smoothIterations;
        mesh::taubinSmooth(out.mesh, t);
    }
    out.timings.smooth = clock.elapsedMs();
    clock.restart();
    if (options.decimate > 0 && out.mesh.faceCount() > options.decimate) {
        mesh::DecimateOptions d;
        d.targetFaces = options.decimate;
        out.mesh = mesh::decimate(out.mesh, d).mesh;
    }
    out.timings.decimate = clock.elapsedMs();
    return out;
}

}  // namespace

TissueSurface extractBoneSurface(const Volume& ct, const TissueSurfaceOptions& options,
                                 const BoneCleanupOptions& cleanup) {
    return extractTissue(ct, options, [&](VoxelMask& m) { return cleanBoneMask(m, ct.spacing(), cleanup); });
}

TissueSurface extractSkinSurface(const Volume& ct, const TissueSurfaceOptions& options,
                                 const SkinCleanupOptions& cleanup) {
    return extractTissue(ct, options, [&](VoxelMask& m) { return cleanSkinMask(m, ct.spacing(), cleanup); });
}

}  // namespace likeness::volume

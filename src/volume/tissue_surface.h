#pragma once
// The CT-to-mesh pipeline that `likeness segment` runs for bone and for skin: threshold, mask
// cleanup, watertight isosurface closed at the scan border, small pieces dropped, optional Taubin
// smoothing and decimation; with the time of each stage.

#include <cstddef>

#include "mesh/triangle_mesh.h"
#include "volume/mask_cleanup.h"
#include "volume/volume.h"

namespace likeness::volume {

struct TissueSurfaceOptions {
    double threshold = 0.0;       // iso level in the volume's units (HU when hounsfield())
    double minPieceShare = 0.01;  // drop surface pieces with fewer faces than this share of the largest
    int smoothIterations = 0;     // Taubin lambda|mu pairs (0 = none)
    std::size_t decimate = 0;     // at most this many triangles (0 = keep all)
};

struct TissueSurfaceTimings {  // wall-clock ms per stage
    double threshold = 0, cleanup = 0, isosurface = 0, pieces = 0, smooth = 0, decimate = 0;
    double total() const { return threshold + cleanup + isosurface + pieces + smooth + decimate; }
};

struct TissueSurface {
    mesh::TriangleMesh mesh;  // closed, consistently oriented (normals out of the tissue), mm
    CleanupReport cleanup;
    TissueSurfaceTimings timings;
};

// Bone: cleanBoneMask keeps the skull's components (cranium, mandible) and drops table and debris.
TissueSurface extractBoneSurface(const Volume& ct, const TissueSurfaceOptions& options,
                                 const BoneCleanupOptions& cleanup = {});

// Skin: cleanSkinMask keeps the head, cut free of sheets and table, as one closed outer surface.
TissueSurface extractSkinSurface(const Volume& ct, const TissueSurfaceOptions& options,
                                 const SkinCleanupOptions& cleanup = {});

}  // namespace likeness::volume

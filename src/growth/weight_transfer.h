#pragma once
// Transfer Weights (seed 002, "Auxiliary Tools"): a first approximation of a new mesh's weights from a
// painted, similar mesh. The new mesh is aligned onto the painted one (a similarity from landmark
// pairs, then closest-point iterations), and every layer is read at the closest point of the painted
// mesh by barycentric interpolation.

#include <map>
#include <string>

#include "core/similarity_fit.h"
#include "growth/growth_weights.h"
#include "mesh/triangle_mesh.h"

namespace likeness::growth {

struct TransferOptions {
    int iterations = 30;          // closest-point iterations after the landmark fit
    double convergenceMm = 1e-4;  // stop when no sample's closest point moves more than this
    std::size_t samples = 4000;   // vertices of the new mesh used by the iterations (every k-th)
    double landmarkWeight = 4.0;  // weight of a landmark pair against one closest-point pair
    double maxDistanceMm = 10.0;  // vertices farther than this from the painted mesh get no weights
    bool allowScale = true;       // similarity (true) or rigid alignment
};

struct TransferResult {
    GrowthWeights weights;  // for the new mesh; layer vertices are the new mesh's landmark vertices
    Similarity transform;   // new mesh -> painted mesh
    int landmarkPairs = 0;  // pairs used for the first fit (0: centroid and size only)
    int iterations = 0;
    double landmarkRmsMm = 0.0;  // landmark pairs after alignment
    double residualRmsMm = 0.0;  // every new vertex to the painted mesh, after alignment
    double residualMaxMm = 0.0;
    double coverage = 0.0;  // fraction of new vertices within maxDistanceMm
};

// `toLandmarks` maps landmark names to vertices of `to` (may be empty or partial); pairs are formed with
// the painted mesh's layer vertices of the same names. With fewer than three pairs the first fit matches
// centroids and sizes. A landmark of `from` without a vertex on `to` gets the vertex of `to` nearest to
// it after alignment. Throws Error when `fromWeights` is not sized to `from`.
TransferResult transferWeights(const mesh::TriangleMesh& from, const GrowthWeights& fromWeights,
                               const mesh::TriangleMesh& to, const std::map<std::string, int>& toLandmarks,
                               const TransferOptions& options = {});

}  // namespace likeness::growth

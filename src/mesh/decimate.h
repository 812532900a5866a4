#pragma once
// Reduction to a target triangle count by edge collapse with quadric error (meshoptimizer's
// meshopt_simplify), after welding coincident vertices so that the surface is connected.

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct DecimateOptions {
    std::size_t targetFaces = 10000;  // stop at or below this many triangles
    double maxRelativeError = 1.0;    // error bound as a fraction of the mesh extent; 1 = the count decides
    double weldTolerance = 0.0;       // mm; vertices this close are merged first (0 = exactly equal)
    bool lockBoundary = false;        // never move vertices of open boundaries (e.g. the neck)
};

struct DecimateResult {
    TriangleMesh mesh;         // the simplified mesh (unused vertices removed; normals recomputed if present)
    std::size_t faces = 0;     // achieved triangle count (may stay above the target if the error bound stops it)
    double relativeError = 0;  // meshoptimizer's error, as a fraction of the mesh extent
    double errorMm = 0;        // the same error in mm
};

// Simplifies a copy of `mesh`; `mesh` is unchanged. O(F log F).
DecimateResult decimate(const TriangleMesh& mesh, const DecimateOptions& options = {});

}  // namespace likeness::mesh

#pragma once
// Taubin lambda|mu smoothing: removes high-frequency noise (scanner or marching-cubes ripples)
// without the shrinkage of plain Laplacian smoothing.

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct TaubinOptions {
    double lambda = 0.5;            // shrinking step, 0 < lambda < 1
    double mu = -0.53;              // inflating step, mu < -lambda (pass-band k_PB = 1/lambda + 1/mu ~ 0.11)
    int iterations = 10;            // lambda|mu pairs
    bool keepBoundaryFixed = true;  // vertices on boundary edges do not move (an open neck stays put)
};

// Smooths `mesh` in place with the uniform (umbrella) Laplacian; recomputes normals when the mesh
// has them. O(iterations × E).
void taubinSmooth(TriangleMesh& mesh, const TaubinOptions& options = {});

}  // namespace likeness::mesh

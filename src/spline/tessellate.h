#pragma once
// Tessellation of a surface into a TriangleMesh with (u,v) per vertex (the plain data the view
// uploads). Periodic u shares the seam vertices; a closed crown ends in one pole vertex, so the
// mesh is watertight except for the open neck boundary.

#include "mesh/triangle_mesh.h"
#include "spline/hierarchical_surface.h"
#include "spline/tensor_surface.h"

namespace likeness::spline {

struct TessellationOptions {
    int samplesU = 128;  // vertices around (periodic) or intervals across (open)
    int samplesV = 128;  // intervals from v = 0 to v = 1
    bool normals = true;
};

// Cost: separable grid evaluation, O(samplesU * samplesV) with a small constant.
mesh::TriangleMesh tessellate(const TensorSurface& surface, const TessellationOptions& options = {});
mesh::TriangleMesh tessellate(const HierarchicalSurface& surface, const TessellationOptions& options = {});
// Into `out`, reusing its buffers: no allocation when the resolution is unchanged (interactive
// refits re-tessellate every frame).
void tessellate(const TensorSurface& surface, const TessellationOptions& options, mesh::TriangleMesh& out);

}  // namespace likeness::spline

#pragma once
// Dowels as triangles: a 12-sided stick from base to tip and a sphere on the tip, with normals and
// per-vertex colours (the residual's), ready for one GpuMesh draw.

#include <vector>

#include "mesh/triangle_mesh.h"
#include "render/scene.h"

namespace likeness::render {

// One stick (radius style.radiusMm) and tip sphere (style.tipRadiusMm) per dowel, both 1.6 times as thick
// when highlighted; dowels with base and tip closer than 1e-6 mm get the sphere only. Cost: ~170 vertices
// per dowel.
mesh::TriangleMesh dowelGlyphs(const std::vector<SceneDowel>& dowels, const DowelStyle& style);

}  // namespace likeness::render

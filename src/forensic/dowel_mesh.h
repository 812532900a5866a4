#pragma once
// Dowels as geometry for a scene file: each a closed hexagonal stick from its base to its tip.

#include <vector>

#include "core/types.h"
#include "mesh/triangle_mesh.h"

namespace likeness::forensic {

// One closed six-sided prism of `radiusMm` per (base, tip) pair; pairs closer than 1e-6 mm are skipped.
mesh::TriangleMesh dowelMesh(const std::vector<Vec3>& bases, const std::vector<Vec3>& tips, double radiusMm = 0.6);

}  // namespace likeness::forensic

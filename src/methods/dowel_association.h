#pragma once
// Which head parameter (u,v) an unnamed dowel pulls: the point where the dowel's line (through its tip,
// along its direction) meets the aligned head, nearest to the tip; the closest point of the head where
// the line misses it. Seed 002 did this by hand and wished it automatic.

#include <vector>

#include "core/types.h"
#include "mesh/triangle_mesh.h"

namespace likeness::methods {

// `head`: a tessellation of the aligned head carrying (u,v) per vertex (spline::tessellate). Returns one
// (u,v) per tip, u in [0, 1) around, v in [0, 1] up; `missed` (optional) flags the closest-point fallbacks.
std::vector<Vec2> associateDowels(const mesh::TriangleMesh& head, const std::vector<Vec3>& tips,
                                  const std::vector<Vec3>& directions, std::vector<bool>* missed = nullptr);

}  // namespace likeness::methods

#pragma once
// Merges vertices closer than a tolerance, so that faces written as separate triangles (STL,
// unindexed glTF) share vertices again.

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Merges every vertex within `tolerance` mm of an earlier kept vertex into it (greedy, in vertex
// order; tolerance 0 merges exactly equal positions only) and renumbers the faces. Normals of a
// merged group are averaged; the first (u,v) is kept. Faces that collapse are kept: run
// removeDegenerateFaces afterwards. Returns the number of vertices removed. O(V) expected.
std::size_t weldVertices(TriangleMesh& mesh, double tolerance = 0.0);

}  // namespace likeness::mesh

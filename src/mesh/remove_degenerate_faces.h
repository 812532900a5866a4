#pragma once
// Drops faces that have no area: a repeated vertex index, or an area at most a threshold.

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Removes faces with a repeated index or with area <= `minArea` mm² (0: exactly zero area, such
// as three collinear corners). Vertices are kept. Returns the number of faces removed.
std::size_t removeDegenerateFaces(TriangleMesh& mesh, double minArea = 0.0);

}  // namespace likeness::mesh

#pragma once
// Drops faces that use the same three vertices as an earlier face, in any order or orientation.

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Keeps the first of every set of faces over the same three vertices (so a doubly-listed face
// and a back-to-back pair both collapse to one). Returns the number removed. O(F log F).
std::size_t removeDuplicateFaces(TriangleMesh& mesh);

}  // namespace likeness::mesh

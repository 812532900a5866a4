#pragma once
// Binary STL output: an 80-byte header, the triangle count, and per triangle its unit normal and
// three float corners (little-endian). STL has no shared vertices, normals per vertex or (u,v).

#include <iosfwd>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Writes `mesh` as binary STL to `out` (opened in binary mode); facet normals from the winding.
void writeStl(std::ostream& out, const TriangleMesh& mesh);

}  // namespace likeness::mesh

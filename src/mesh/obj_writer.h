#pragma once
// Wavefront OBJ output: v, vn and vt (the mesh's (u,v)) lines, and faces that reference them.

#include <iosfwd>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

void writeObj(std::ostream& out, const TriangleMesh& mesh);

}  // namespace likeness::mesh

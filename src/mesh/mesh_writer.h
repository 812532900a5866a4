#pragma once
// Writes a mesh to a file chosen by its extension (.ply, .obj), atomically.

#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Throws Error naming the path for an unknown extension or a failed write.
void writeMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace likeness::mesh

#pragma once
// Writes a mesh to a file chosen by its extension, atomically: .ply (binary), .obj, .stl
// (binary), .off, and .gltf / .glb (a scene with a single node named "mesh").

#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Throws Error naming the path for an unknown extension or a failed write.
void writeMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace likeness::mesh

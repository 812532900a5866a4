#pragma once
// glTF 2.0 output of a scene: one node per named mesh (e.g. "skull", "face-normal", "dowels"),
// with float positions, normals when the mesh has them, and 32-bit indices in one buffer.

#include <iosfwd>
#include <string>
#include <vector>

#include "mesh/named_mesh.h"

namespace likeness::mesh {

// Writes the scene to `out`: binary .glb when `binary`, else .gltf JSON with the buffer embedded
// as base64. A mesh without faces becomes a node without a mesh (its name is kept).
void writeGltfScene(std::ostream& out, const std::vector<NamedMesh>& scene, bool binary);

// Writes the scene to `path` atomically, .glb (binary) or .gltf by extension; throws Error
// naming the path for another extension or a failed write.
void writeGltfScene(const std::string& path, const std::vector<NamedMesh>& scene);

}  // namespace likeness::mesh

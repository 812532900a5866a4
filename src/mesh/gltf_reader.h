#pragma once
// glTF 2.0 input (.gltf with embedded or external buffers, and binary .glb) through tinygltf.
// Every node of the default scene that holds a mesh contributes its TRIANGLES, TRIANGLE_STRIP and
// TRIANGLE_FAN primitives, with the node's world transform applied to positions and normals; point and
// line primitives are skipped with a warning. glTF 1.0 and Draco compression are refused by name.
// Images are never decoded.

#include <iosfwd>
#include <string>
#include <vector>

#include "mesh/named_mesh.h"

namespace likeness::mesh {

// One NamedMesh per mesh-holding node (node name, else mesh name, else "node<i>"). `baseDir`
// resolves external buffer URIs ("" = current folder). Throws Error naming `name`.
std::vector<NamedMesh> readGltfScene(std::istream& in, const std::string& name, const std::string& baseDir = "");

// All meshes of readGltfScene merged into one. Throws Error when the scene has no triangles (saying so
// when it has only points and lines).
TriangleMesh readGltf(std::istream& in, const std::string& name, const std::string& baseDir = "");

}  // namespace likeness::mesh

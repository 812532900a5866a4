#pragma once
// Reads a mesh file chosen by its extension (.obj .stl .ply .off .gltf .glb), converts it to mm
// and checks it: every read ends with TriangleMesh::validate.

#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct ReadOptions {
    double scale = 1.0;               // file units -> mm: 10 for cm, 1000 for m, 25.4 for inches; > 0
    bool expectSkull = false;         // the caller loads a skull: check its size (below)
    bool warnImplausibleSize = true;  // with expectSkull: logWarning when an axis is outside 60-300 mm
};

// Reads and scales the mesh at `path`. Throws Error "<path>: <what> (line N / byte N)" for a file
// that cannot be read or is malformed, for an unknown extension and for a non-positive scale.
TriangleMesh readMesh(const std::string& path, const ReadOptions& options = {});

}  // namespace likeness::mesh

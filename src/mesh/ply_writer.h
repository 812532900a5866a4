#pragma once
// PLY output (binary little-endian by default, or ASCII): positions, and normals and (u,v)
// when the mesh has them; faces as uchar-counted int lists.

#include <iosfwd>
#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct PlyWriteOptions {
    bool binary = true;    // little-endian binary; false writes ASCII
    bool withNormals = true;
    bool withUvs = true;   // written as the properties "u" and "v"
};

void writePly(std::ostream& out, const TriangleMesh& mesh, const PlyWriteOptions& options = {});

}  // namespace likeness::mesh

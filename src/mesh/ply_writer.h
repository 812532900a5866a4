#pragma once
// PLY output (binary little-endian by default, or ASCII): positions, and normals, (u,v) and colours
// when the mesh has them; faces as uchar-counted int lists.

#include <iosfwd>
#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct PlyWriteOptions {
    bool binary = true;    // little-endian binary; false writes ASCII
    bool withNormals = true;
    bool withUvs = true;   // written as the properties "u" and "v"
    bool withColors = true;  // written as the uchar properties "red", "green", "blue"
};

void writePly(std::ostream& out, const TriangleMesh& mesh, const PlyWriteOptions& options = {});

}  // namespace likeness::mesh

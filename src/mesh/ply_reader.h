#pragma once
// PLY input: ASCII, binary_little_endian and binary_big_endian. Reads vertex x y z (any scalar
// type) and optional nx ny nz, and the face list `vertex_indices` (or `vertex_index`) with any
// integer count and index types; polygons are triangulated (triangulatePolygon). Other properties and elements
// are skipped, and so, with a warning, are header lines without a keyword before the first element
// (Blender 2.4x writes "Created by Blender3D ..." without `comment`).

#include <iosfwd>
#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Reads a PLY from `in`; `name` prefixes every error message, with the header line, data line
// (ASCII) or byte offset (binary) where the problem was found.
TriangleMesh readPly(std::istream& in, const std::string& name);

}  // namespace likeness::mesh

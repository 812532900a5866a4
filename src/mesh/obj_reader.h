#pragma once
// Wavefront OBJ input: `v` positions, `vn` normals, `f` faces in the forms i, i/t, i//n and i/t/n
// with 1-based or negative (relative) indices; polygons are triangulated (triangulatePolygon). Texture
// coordinates, groups and materials are ignored.

#include <iosfwd>
#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Reads an OBJ from `in`; `name` (usually the path) prefixes every error message, which also
// gives the line. Normals are kept when every face corner names one (first one wins per vertex).
TriangleMesh readObj(std::istream& in, const std::string& name);

}  // namespace likeness::mesh

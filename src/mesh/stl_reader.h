#pragma once
// STL input, ASCII or binary. A file is binary when its size is exactly 84 + 50 × (the count in
// bytes 80–83); otherwise it must be ASCII ("solid ..."). Duplicate vertices are welded by exact
// position so the result is an indexed mesh; facet normals are ignored.

#include <iosfwd>
#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Reads an STL from `in`; `name` prefixes every error message (with the line or byte offset).
TriangleMesh readStl(std::istream& in, const std::string& name);

}  // namespace likeness::mesh

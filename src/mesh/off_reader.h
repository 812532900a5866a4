#pragma once
// OFF input (ASCII; also the COFF / NOFF / CNOFF variants): a header, "#V #F #E" counts, one
// vertex per line, then faces as "n i1 ... in" (polygons triangulated by triangulatePolygon, trailing colours
// ignored). '#' starts a comment anywhere. Binary OFF is rejected with a clear error.

#include <iosfwd>
#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Reads an OFF from `in`; `name` prefixes every error message, which also gives the line.
TriangleMesh readOff(std::istream& in, const std::string& name);

}  // namespace likeness::mesh

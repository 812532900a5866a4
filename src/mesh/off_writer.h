#pragma once
// ASCII OFF output: "OFF", the counts, one vertex per line and "3 i j k" faces. Normals and
// (u,v) are not written (OFF has no standard place for them).

#include <iosfwd>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Writes `mesh` as ASCII OFF to `out`, positions with 10 significant digits.
void writeOff(std::ostream& out, const TriangleMesh& mesh);

}  // namespace likeness::mesh

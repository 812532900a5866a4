#pragma once
// Drops vertices no face uses and renumbers the faces (keeps normals, (u,v) and colours in step).

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Returns the number of vertices removed. Vertex order is otherwise preserved.
std::size_t removeUnreferencedVertices(TriangleMesh& mesh);

}  // namespace likeness::mesh

#pragma once
// Angle-weighted vertex normals (Thürmer & Wüthrich 1998): each face adds its unit normal times
// the corner angle at the vertex, so the result does not depend on how a region is triangulated.
// The area-weighted variant is TriangleMesh::computeVertexNormals.

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Replaces `mesh.normals` with unit angle-weighted normals (zero where undefined, e.g. an
// isolated vertex). O(F).
void computeAngleWeightedNormals(TriangleMesh& mesh);

}  // namespace likeness::mesh

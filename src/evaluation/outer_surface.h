#pragma once
// The outer skin of a true-skin mesh: the triangles that can be seen from outside the head. Meshes of real
// heads carry surfaces that are not the skin one sees — the statistical skin's inner lips and oral
// cavity, a CT skin's airways and sinuses — and a reconstruction, one closed surface, should not be
// scored against them.
//
// A triangle is outer when at least one ray from just off its centroid, on either side, along its normal
// or tilted from it within `coneDeg`, leaves the mesh without hitting it. The mesh's openings (an open
// neck) are closed for the test, so nothing inside sees out through them.

#include "mesh/triangle_mesh.h"

namespace likeness::evaluation {

struct OuterSurfaceOptions {
    int coneRays = 8;        // rays around the normal on each side, besides the normal itself
    double coneDeg = 45.0;   // their tilt from the normal
    double offsetMm = 0.01;  // the rays start this far off the triangle
};

struct OuterSurfaceReport {
    int faces = 0, outerFaces = 0;
    double area = 0.0, outerArea = 0.0;  // mm²
};

// The triangles of `mesh` that see out, with the vertices they use (renumbered; the other vertex data kept).
mesh::TriangleMesh outerSurface(const mesh::TriangleMesh& mesh, const OuterSurfaceOptions& options = {},
                                OuterSurfaceReport* report = nullptr);

}  // namespace likeness::evaluation

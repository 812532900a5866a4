#pragma once
// Interpenetration after growing (seed 002, Future Work: "as two vertices grow towards each other it is
// possible they will intersect"): faces that cross other faces, and vertices whose path crossed another
// part of the mesh, found with likeness::raycast; and prevention by sub-stepping the growth.

#include <span>
#include <utility>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace likeness::growth {

struct InterpenetrationReport {
    std::vector<std::pair<int, int>> facePairs;  // crossing faces (f < g) that share no vertex
    std::vector<int> faces;                      // every face of a pair, ascending
    std::vector<int> crossedVertices;            // ascending

    bool clean() const { return facePairs.empty() && crossedVertices.empty(); }
};

// Pairs of faces that cross without sharing a vertex: every edge is cast as a segment (endpoints
// excluded) through an Embree BVH of the mesh. O(E log F), parallel (TBB).
std::vector<std::pair<int, int>> selfIntersections(const mesh::TriangleMesh& mesh);

// Vertices whose straight path from before[v] to after.positions[v] passes through a face that does not
// contain v: the motion of every vertex is split into `samples` equal intervals and each interval's path
// is checked against the mesh at the interval's end (end points excluded), so that a part that moves
// through where a vertex used to be does not count. O(samples × V log F), parallel.
std::vector<int> crossedVertices(std::span<const Vec3> before, const mesh::TriangleMesh& after, int samples = 8);

// Both checks on a grown mesh. Face pairs that already cross in `before` are left out, and so are the
// vertices of those faces and crossings through them, so that a mesh that came in with defects (the folded
// ears of a scan) reports only what growing added. `samples` as for crossedVertices.
InterpenetrationReport checkInterpenetration(const mesh::TriangleMesh& before, const mesh::TriangleMesh& after,
                                             int samples = 8);

struct SubstepOptions {
    int steps = 8;       // the displacement is applied in this many equal steps
    int maxRounds = 10;  // re-checks within a step after freezing offenders
};

struct PreventionResult {
    mesh::TriangleMesh mesh;           // the grown mesh with frozen vertices held where they collided
    std::vector<int> frozenVertices;   // ascending
    double keptFraction = 1.0;         // Σ|displacement applied| / Σ|displacement asked|
    InterpenetrationReport remaining;  // checkInterpenetration(before, mesh, steps)
};

// Moves every vertex from `before` towards grown[v] in `steps` equal steps; after each step a vertex
// whose step crossed the mesh, or that belongs to a newly crossing face, is put back and frozen there.
// O(steps × rounds × (V + E) log F).
PreventionResult preventInterpenetration(const mesh::TriangleMesh& before, std::span<const Vec3> grown,
                                         const SubstepOptions& options = {});

}  // namespace likeness::growth

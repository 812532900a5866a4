#pragma once
// Edge-based topology checks: how many faces share each undirected edge, boundary loops.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct EdgeCounts {
    std::size_t edges = 0;          // distinct undirected edges
    std::size_t boundaryEdges = 0;  // edges with exactly one face
    std::size_t nonManifoldEdges = 0;  // edges with three or more faces
    std::size_t inconsistentEdges = 0; // interior edges whose two faces run the same direction (flipped orientation)
};

// Counts edges by their number of incident faces. O(F log F).
EdgeCounts countEdges(const TriangleMesh& mesh);

// Whether the mesh is closed and consistently oriented outward: every edge shared by exactly two faces
// running it in opposite directions, and a positive enclosed volume. Then only front faces can be
// seen from outside it, and a renderer may cull back faces. O(F log F).
bool isClosedOutward(const TriangleMesh& mesh);

// Boundary loops as ordered vertex lists (each loop once). Assumes a manifold boundary.
std::vector<std::vector<int>> boundaryLoops(const TriangleMesh& mesh);

}  // namespace likeness::mesh

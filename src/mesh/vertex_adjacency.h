#pragma once
// Vertex neighbours along the mesh edges and the faces around each vertex, in compressed rows: the
// one-rings every smoothing, geodesic-distance, brush or intersection query walks.

#include <span>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct VertexAdjacency {
    std::vector<int> offsets;     // #V + 1: the neighbours of v are neighbours[offsets[v] .. offsets[v+1])
    std::vector<int> neighbours;  // 2 #E vertex indices, ascending within each row
    std::vector<char> boundary;   // #V: 1 where the vertex lies on an edge with a single face

    std::span<const int> of(int v) const {
        return {neighbours.data() + offsets[v], static_cast<std::size_t>(offsets[v + 1] - offsets[v])};
    }
};

// Builds the adjacency of `mesh`'s edges (degenerate edges a-a skipped). O(F log F) by sorting.
VertexAdjacency vertexAdjacency(const TriangleMesh& mesh);

// The faces around each vertex, in compressed rows.
struct VertexFaces {
    std::vector<int> offsets;  // #V + 1
    std::vector<int> faces;    // 3 #F face indices, ascending within each row

    std::span<const int> of(int v) const {
        return {faces.data() + offsets[v], static_cast<std::size_t>(offsets[v + 1] - offsets[v])};
    }
};

// The faces incident to each vertex (a face repeating a vertex is listed once for it). O(V + F).
VertexFaces vertexFaces(const TriangleMesh& mesh);

}  // namespace likeness::mesh

#pragma once
// Distances over the surface from one vertex, up to a radius: the falloff distance of the automatic
// growth weights. Dijkstra's order with a planar unfolding update across each triangle, so that paths
// may cross faces instead of zig-zagging along edges.

#include <utility>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "mesh/vertex_adjacency.h"

namespace likeness::growth {

// Keeps the mesh's one-rings for repeated queries; the mesh must outlive it.
class GeodesicDistance {
  public:
    explicit GeodesicDistance(const mesh::TriangleMesh& mesh);

    // (vertex, distance mm) for every vertex within maxDistance of `source`, in the order they are settled
    // (ascending distance). With `edgesOnly` the plain Dijkstra distance along the edges (which
    // overestimates by up to 2/sqrt(3) on a regular triangulation). O(V) to set up plus O(k log k) for the k
    // vertices reached.
    std::vector<std::pair<int, double>> from(int source, double maxDistance, bool edgesOnly = false) const;

    const mesh::VertexAdjacency& adjacency() const { return adjacency_; }

  private:
    const mesh::TriangleMesh& mesh_;
    mesh::VertexAdjacency adjacency_;
    mesh::VertexFaces faces_;
};

}  // namespace likeness::growth

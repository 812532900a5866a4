#pragma once
// The weight-layer edit the studio's Krayola brush calls: one dab adds to, subtracts from, smooths or
// erases one layer within a radius around a point, with a falloff, touching only the vertices inside.

#include <cstdint>
#include <span>
#include <vector>

#include "growth/sparse_weights.h"
#include "mesh/triangle_mesh.h"
#include "mesh/vertex_adjacency.h"

namespace likeness::growth {

enum class BrushMode {
    Add,       // w + strength · f, up to 1 (a weight above 1 is left as it is)
    Subtract,  // w - strength · f, down to 0 (a negative weight is left as it is)
    Smooth,    // towards the mean of the one-ring by strength · f
    Erase,     // w · (1 - strength · f)
};

enum class BrushFalloff {
    Constant,  // f = 1 inside the radius
    Linear,    // f = 1 - d / r
    Smooth,    // f = 1 - 3 (d/r)^2 + 2 (d/r)^3
};

struct BrushDab {
    Vec3 center = Vec3::Zero();  // mm, usually a picked point on the mesh
    double radiusMm = 10.0;      // > 0
    double strength = 0.5;       // in [0, 1]
    BrushMode mode = BrushMode::Add;
    BrushFalloff falloff = BrushFalloff::Smooth;
};

// One vertex's weight before and after a dab: the undo record, and the vertices to re-grow.
struct WeightChange {
    int vertex = -1;
    float before = 0.0f;
    float after = 0.0f;
};

// Holds a uniform grid over the mesh's vertices and their one-rings for repeated dabs. The mesh must
// outlive the brush; it does not change.
class WeightBrush {
  public:
    // O(V log V) (sorting the vertices into grid cells) plus the adjacency.
    explicit WeightBrush(const mesh::TriangleMesh& mesh);

    // Applies `dab` to `layer` (sized to the mesh); returns the weights that changed, in ascending vertex
    // order. O(vertices within the radius + grid cells it overlaps).
    std::vector<WeightChange> apply(SparseWeights& layer, const BrushDab& dab) const;

    // Vertices within `radius` of `center` (Euclidean), ascending.
    std::vector<int> verticesWithin(const Vec3& center, double radius) const;

    // Puts the weights of `changes` back to their `before` values.
    static void undo(SparseWeights& layer, std::span<const WeightChange> changes);

    double cellSizeMm() const { return cell_; }

  private:
    const mesh::TriangleMesh& mesh_;
    mesh::VertexAdjacency adjacency_;
    double cell_ = 1.0;
    Vec3 origin_ = Vec3::Zero();
    std::vector<std::uint64_t> cellKeys_;  // sorted, unique keys of non-empty cells
    std::vector<int> cellStart_;           // #cells + 1 into cellVertices_
    std::vector<int> cellVertices_;
};

}  // namespace likeness::growth

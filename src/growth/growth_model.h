#pragma once
// The growth model of seed 002, equations 1-3: every vertex v moves by
//   v_new = v + Σ_l ( N_v · g_e(l) · E(v,l) + Δl · S(v,l) )
// where Δl is landmark l's growth vector between the two ages, g_e(l) = Δl · N_l its expansion (the
// projection of Δl onto the unit surface normal at the landmark), N_v the unit normal at v, and E, S
// the expansion and shift weights. Sign convention: normals point out of the bone (faces counter-
// clockwise seen from outside); g_e is the SIGNED length of the projection, so a landmark that moves
// inwards (a shrinking region, or growing backwards in time) gives a negative expansion and pulls its
// region in along the normals. (The seed writes |g_e(l)|; with a magnitude, shrinking would be impossible.)
// Vertices in the no-growth mask do not move.

#include <span>
#include <vector>

#include "growth/growth_landmark.h"
#include "growth/growth_weights.h"
#include "mesh/triangle_mesh.h"

namespace likeness::growth {

// What one landmark contributes: Δl (mm) and g_e(l) = Δl · N_l (mm, signed).
struct LandmarkGrowth {
    Vec3 delta = Vec3::Zero();
    double expansion = 0.0;
};

// LandmarkGrowth for a growth vector `delta` at a landmark with unit normal `normal`.
LandmarkGrowth landmarkGrowth(const Vec3& delta, const Vec3& normal);

// A compiled growth model for repeated growing with the same mesh and weights (an age slider): the
// layers are gathered per vertex once, then grow() is one parallel pass over the vertices.
class Grower {
  public:
    // `positions` and unit `normals` (#V each) must outlive the Grower; weights are copied in compact
    // form (6 bytes per non-zero weight), masked vertices left out. O(#V + non-zero weights). Throws Error
    // beyond 65536 landmarks.
    Grower(std::span<const Vec3> positions, std::span<const Vec3> normals, const GrowthWeights& weights);

    // Equation 3 for every vertex: out (resized to #V) = grown positions. growth[i] belongs to
    // weights.layers[i]. Parallel (TBB); reusing `out` between calls avoids page faults.
    void grow(std::span<const LandmarkGrowth> growth, std::vector<Vec3>& out) const;

    std::size_t vertexCount() const { return positions_.size(); }
    // Non-zero (vertex, landmark) weights compiled, both layers.
    std::size_t entryCount() const { return shift_.layers.size() + expansion_.layers.size(); }

  private:
    // One layer kind gathered per vertex: row v is [offsets[v], offsets[v+1]) of (landmark, weight); 6 bytes
    // a weight, which is what a pass over a million vertices reads.
    struct Rows {
        std::vector<std::uint32_t> offsets;  // #V + 1, or empty when the kind has no weight at all
        std::vector<std::uint16_t> layers;
        std::vector<float> weights;
    };
    static Rows gather(const GrowthWeights& weights, bool expansion);

    std::span<const Vec3> positions_;
    std::span<const Vec3> normals_;
    Rows shift_, expansion_;
};

// Equation 3 for the listed vertices only, read straight from the layers: out[v] for v in `vertices`
// (the re-grow after a brush stroke). O(|vertices| × layers).
void growVertices(std::span<const Vec3> positions, std::span<const Vec3> normals, const GrowthWeights& weights,
                  std::span<const LandmarkGrowth> growth, std::span<const int> vertices, std::vector<Vec3>& out);

struct GrowOptions {
    double fromAge = 0.0;  // years: the age of the input mesh
    double toAge = 0.0;    // years; below fromAge grows backwards
    Interpolation interpolation = Interpolation::Linear;
};

struct GrowResult {
    mesh::TriangleMesh mesh;             // grown positions, the input's faces, normals recomputed if it had any
    std::vector<LandmarkGrowth> growth;  // per weights layer
    std::vector<Vec3> normals;           // the unit normals N_v used (angle-weighted, of the input mesh)
};

// One shot: angle-weighted normals of `mesh`, Δl of each layer's landmark from its keyframes, equation 3.
// Throws Error when the weights are for another vertex count or name a landmark `landmarks` lacks.
GrowResult growMesh(const mesh::TriangleMesh& mesh, std::span<const GrowthLandmark> landmarks,
                    const GrowthWeights& weights, const GrowOptions& options);

// The same with the growth vectors given per landmark (targets from an atlas or a landmark picker):
// deltas[i] is the Δl of landmarks[i].
GrowResult growMesh(const mesh::TriangleMesh& mesh, std::span<const GrowthLandmark> landmarks,
                    std::span<const Vec3> deltas, const GrowthWeights& weights);

}  // namespace likeness::growth

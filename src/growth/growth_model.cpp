// Seed 002, "Craniofacial Growth", equations 1-3 (expansion along the vertex normal, shift along the
// landmark's growth vector); sign convention in growth_model.h.
#include "growth/growth_model.h"

#include <tbb/parallel_for.h>

#include <cassert>
#include <cstring>

#if defined(__x86_64__) && defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/error.h"
#include "mesh/vertex_normals.h"

namespace likeness::growth {
namespace {

// The grown positions are written once and not read back by the pass: non-temporal stores skip reading
// each output cache line before overwriting it (a third of the memory traffic of a pass).
inline void storeStreaming(Vec3& target, const Vec3& value) {
#if defined(__x86_64__) && defined(__SSE2__)
    auto* out = reinterpret_cast<long long*>(target.data());
    long long bits[3];
    std::memcpy(bits, value.data(), sizeof bits);
    for (int k = 0; k < 3; ++k) _mm_stream_si64(out + k, bits[k]);
#else
    target = value;
#endif
}

inline void finishStreaming() {
#if defined(__x86_64__) && defined(__SSE2__)
    _mm_sfence();
#endif
}

// growth[i] for weights.layers[i] from the landmark of the same name; deltas[k] belongs to landmarks[k].
std::vector<LandmarkGrowth> layerGrowth(std::span<const GrowthLandmark> landmarks, std::span<const Vec3> deltas,
                                        std::span<const Vec3> normals, const GrowthWeights& weights) {
    std::vector<LandmarkGrowth> growth;
    for (const LandmarkWeights& layer : weights.layers) {
        std::size_t k = 0;
        while (k < landmarks.size() && landmarks[k].name != layer.landmark) ++k;
        if (k == landmarks.size())
            throw Error("weights layer '" + layer.landmark + "' has no growth landmark of that name");
        const int v = landmarks[k].vertex;
        if (v < 0 || static_cast<std::size_t>(v) >= normals.size())
            throw Error("growth landmark '" + landmarks[k].name + "': vertex " + std::to_string(v) +
                        " is outside the mesh (" + std::to_string(normals.size()) + " vertices)");
        growth.push_back(landmarkGrowth(deltas[k], normals[static_cast<std::size_t>(v)]));
    }
    return growth;
}

GrowResult growWith(const mesh::TriangleMesh& mesh, std::span<const GrowthLandmark> landmarks,
                    std::span<const Vec3> deltas, const GrowthWeights& weights) {
    if (weights.vertexCount != mesh.vertexCount())
        throw Error("the weights are for " + std::to_string(weights.vertexCount) + " vertices, the mesh has " +
                    std::to_string(mesh.vertexCount()));
    mesh::TriangleMesh withNormals;
    withNormals.positions = mesh.positions;
    withNormals.faces = mesh.faces;
    mesh::computeAngleWeightedNormals(withNormals);
    GrowResult result;
    result.normals = std::move(withNormals.normals);
    result.growth = layerGrowth(landmarks, deltas, result.normals, weights);
    result.mesh = mesh;
    const Grower grower(mesh.positions, result.normals, weights);
    grower.grow(result.growth, result.mesh.positions);
    if (!result.mesh.normals.empty()) mesh::computeAngleWeightedNormals(result.mesh);
    return result;
}

}  // namespace

LandmarkGrowth landmarkGrowth(const Vec3& delta, const Vec3& normal) {
    return {delta, delta.dot(normal)};
}

Grower::Rows Grower::gather(const GrowthWeights& weights, bool expansion) {
    const std::size_t n = weights.vertexCount;
    Rows rows;
    const auto layerOf = [&](const LandmarkWeights& l) -> const SparseWeights& {
        return expansion ? l.expansion : l.shift;
    };
    std::vector<std::uint32_t> counts(n + 1, 0);
    for (const LandmarkWeights& l : weights.layers)
        layerOf(l).forEach([&](int v, float) {
            if (!weights.masked(v)) ++counts[static_cast<std::size_t>(v) + 1];
        });
    for (std::size_t v = 0; v < n; ++v) counts[v + 1] += counts[v];
    if (counts[n] == 0) return rows;
    rows.offsets = std::move(counts);
    rows.layers.resize(rows.offsets[n]);
    rows.weights.resize(rows.offsets[n]);
    std::vector<std::uint32_t> fill(rows.offsets.begin(), rows.offsets.end() - 1);
    for (std::size_t i = 0; i < weights.layers.size(); ++i)
        layerOf(weights.layers[i]).forEach([&](int v, float w) {
            if (weights.masked(v)) return;
            const std::uint32_t k = fill[static_cast<std::size_t>(v)]++;
            rows.layers[k] = static_cast<std::uint16_t>(i);
            rows.weights[k] = w;
        });
    return rows;
}

Grower::Grower(std::span<const Vec3> positions, std::span<const Vec3> normals, const GrowthWeights& weights)
    : positions_(positions), normals_(normals) {
    assert(positions.size() == normals.size() && positions.size() == weights.vertexCount);
    if (weights.layers.size() > 65536) throw Error("growing supports up to 65536 landmarks");
    shift_ = gather(weights, false);
    expansion_ = gather(weights, true);
}

void Grower::grow(std::span<const LandmarkGrowth> growth, std::vector<Vec3>& out) const {
    const std::size_t n = positions_.size();
    out.resize(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t v = r.begin(); v != r.end(); ++v) {
            Vec3 moved = positions_[v];
            if (!shift_.offsets.empty()) {
                Vec3 shift = Vec3::Zero();
                for (std::uint32_t k = shift_.offsets[v]; k < shift_.offsets[v + 1]; ++k)
                    shift += static_cast<double>(shift_.weights[k]) * growth[shift_.layers[k]].delta;
                moved += shift;
            }
            if (!expansion_.offsets.empty() && expansion_.offsets[v] != expansion_.offsets[v + 1]) {
                double expansion = 0.0;
                for (std::uint32_t k = expansion_.offsets[v]; k < expansion_.offsets[v + 1]; ++k)
                    expansion += growth[expansion_.layers[k]].expansion * static_cast<double>(expansion_.weights[k]);
                moved += expansion * normals_[v];
            }
            storeStreaming(out[v], moved);
        }
        finishStreaming();
    });
}

void growVertices(std::span<const Vec3> positions, std::span<const Vec3> normals, const GrowthWeights& weights,
                  std::span<const LandmarkGrowth> growth, std::span<const int> vertices, std::vector<Vec3>& out) {
    assert(growth.size() == weights.layers.size());
    for (int v : vertices) {
        const auto i = static_cast<std::size_t>(v);
        if (weights.masked(v)) {
            out[i] = positions[i];
            continue;
        }
        double expansion = 0.0;
        Vec3 shift = Vec3::Zero();
        for (std::size_t l = 0; l < growth.size(); ++l) {
            if (const float s = weights.layers[l].shift.get(v); s != 0.0f)
                shift += static_cast<double>(s) * growth[l].delta;
            if (const float e = weights.layers[l].expansion.get(v); e != 0.0f)
                expansion += growth[l].expansion * static_cast<double>(e);
        }
        // The order of the compiled route: the shift sum, then the expansion along the normal.
        out[i] = positions[i] + shift + expansion * normals[i];
    }
}

GrowResult growMesh(const mesh::TriangleMesh& mesh, std::span<const GrowthLandmark> landmarks,
                    const GrowthWeights& weights, const GrowOptions& options) {
    std::vector<Vec3> deltas;
    for (const GrowthLandmark& l : landmarks)
        deltas.push_back(growthVector(l, options.fromAge, options.toAge, options.interpolation));
    return growWith(mesh, landmarks, deltas, weights);
}

GrowResult growMesh(const mesh::TriangleMesh& mesh, std::span<const GrowthLandmark> landmarks,
                    std::span<const Vec3> deltas, const GrowthWeights& weights) {
    assert(deltas.size() == landmarks.size());
    return growWith(mesh, landmarks, deltas, weights);
}

}  // namespace likeness::growth

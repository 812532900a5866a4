// Seed 002, "Craniofacial Growth", equations 1-3 (expansion along the vertex normal, shift along the
// landmark's growth vector); sign convention in growth_model.h.
#include "growth/growth_model.h"

#include <tbb/parallel_for.h>

#include <cassert>

#include "core/error.h"
#include "mesh/vertex_normals.h"

namespace likeness::growth {
namespace {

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

LandmarkGrowth landmarkGrowth(const Vec3& delta, const Vec3& normal) { return {delta, delta.dot(normal)}; }

Grower::Grower(std::span<const Vec3> positions, std::span<const Vec3> normals, const GrowthWeights& weights)
    : positions_(positions), normals_(normals) {
    assert(positions.size() == normals.size() && positions.size() == weights.vertexCount);
    const std::size_t n = positions.size();
    // Counting pass, then fill: row v holds every layer with a non-zero E or S at v, layers ascending.
    offsets_.assign(n + 1, 0);
    const auto counted = [&](int v) { return !weights.masked(v); };
    for (const LandmarkWeights& l : weights.layers) {
        l.expansion.forEach([&](int v, float) {
            if (counted(v)) ++offsets_[static_cast<std::size_t>(v) + 1];
        });
        l.shift.forEach([&](int v, float) {
            if (counted(v) && l.expansion.get(v) == 0.0f) ++offsets_[static_cast<std::size_t>(v) + 1];
        });
    }
    for (std::size_t v = 0; v < n; ++v) offsets_[v + 1] += offsets_[v];
    entries_.resize(offsets_[n]);
    std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t i = 0; i < weights.layers.size(); ++i) {
        const LandmarkWeights& l = weights.layers[i];
        const auto layer = static_cast<std::uint32_t>(i);
        l.expansion.forEach([&](int v, float e) {
            if (counted(v)) entries_[fill[static_cast<std::size_t>(v)]++] = {layer, e, l.shift.get(v)};
        });
        l.shift.forEach([&](int v, float s) {
            if (counted(v) && l.expansion.get(v) == 0.0f) entries_[fill[static_cast<std::size_t>(v)]++] = {layer, 0.0f, s};
        });
    }
}

void Grower::grow(std::span<const LandmarkGrowth> growth, std::vector<Vec3>& out) const {
    const std::size_t n = positions_.size();
    out.resize(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t v = r.begin(); v != r.end(); ++v) {
            double expansion = 0.0;
            Vec3 shift = Vec3::Zero();
            for (std::uint32_t k = offsets_[v]; k < offsets_[v + 1]; ++k) {
                const Entry& e = entries_[k];
                const LandmarkGrowth& g = growth[e.layer];
                expansion += g.expansion * static_cast<double>(e.expansion);
                shift += static_cast<double>(e.shift) * g.delta;
            }
            out[v] = positions_[v] + expansion * normals_[v] + shift;
        }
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
            expansion += growth[l].expansion * static_cast<double>(weights.layers[l].expansion.get(v));
            shift += static_cast<double>(weights.layers[l].shift.get(v)) * growth[l].delta;
        }
        out[i] = positions[i] + expansion * normals[i] + shift;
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

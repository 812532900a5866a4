// Alignment: Umeyama's similarity on the landmark pairs, then ICP (Besl & McKay 1992) with the landmark
// pairs kept in every refit. Interpolation: the closest point of the painted mesh (Embree) and its
// barycentric coordinates, so a vertex that coincides with a painted vertex receives that vertex's weights.
#include "growth/weight_transfer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "raycast/ray_scene.h"

namespace likeness::growth {
namespace {

double rmsRadius(const std::vector<Vec3>& p, const Vec3& c) {
    double s = 0.0;
    for (const Vec3& x : p) s += (x - c).squaredNorm();
    return std::sqrt(s / static_cast<double>(p.size()));
}

Vec3 centroid(const std::vector<Vec3>& p) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& x : p) c += x;
    return c / static_cast<double>(p.size());
}

float interpolate(const SparseWeights& layer, const Vec3i& f, const Vec2& b) {
    const double w = (1.0 - b.x() - b.y()) * layer.get(f[0]) + b.x() * layer.get(f[1]) + b.y() * layer.get(f[2]);
    return static_cast<float>(w);
}

}  // namespace

TransferResult transferWeights(const mesh::TriangleMesh& from, const GrowthWeights& fromWeights,
                               const mesh::TriangleMesh& to, const std::map<std::string, int>& toLandmarks,
                               const TransferOptions& options) {
    if (fromWeights.vertexCount != from.vertexCount())
        throw Error("the painted weights are for " + std::to_string(fromWeights.vertexCount) +
                    " vertices, the painted mesh has " + std::to_string(from.vertexCount()));
    TransferResult result;
    // Landmark pairs: new-mesh vertex -> painted-mesh vertex.
    std::vector<Vec3> landmarkSource, landmarkTarget;
    for (const LandmarkWeights& l : fromWeights.layers) {
        const auto it = toLandmarks.find(l.landmark);
        if (it == toLandmarks.end() || l.vertex < 0) continue;
        if (it->second < 0 || static_cast<std::size_t>(it->second) >= to.vertexCount())
            throw Error("landmark '" + l.landmark + "': vertex " + std::to_string(it->second) +
                        " is outside the new mesh (" + std::to_string(to.vertexCount()) + " vertices)");
        landmarkSource.push_back(to.positions[static_cast<std::size_t>(it->second)]);
        landmarkTarget.push_back(from.positions[static_cast<std::size_t>(l.vertex)]);
    }
    result.landmarkPairs = static_cast<int>(landmarkSource.size());
    SimilarityFitOptions fit;
    fit.allowScale = options.allowScale;
    if (landmarkSource.size() >= 3) {
        result.transform = fitSimilarity(landmarkSource, landmarkTarget, {}, fit);
    } else {
        // Centroids and sizes only: the meshes are taken to share an orientation.
        const Vec3 cTo = centroid(to.positions), cFrom = centroid(from.positions);
        const double s = options.allowScale ? rmsRadius(from.positions, cFrom) / rmsRadius(to.positions, cTo) : 1.0;
        result.transform.scale = Vec3::Constant(s);
        result.transform.translation = cFrom - s * cTo;
    }

    const raycast::RayScene scene(from);
    const std::size_t stride = std::max<std::size_t>(1, to.vertexCount() / std::max<std::size_t>(1, options.samples));
    std::vector<Vec3> samples;
    for (std::size_t v = 0; v < to.vertexCount(); v += stride) samples.push_back(to.positions[v]);
    std::vector<Vec3> previous;
    for (int it = 0; it < options.iterations; ++it) {
        std::vector<Vec3> moved(samples.size());
        for (std::size_t i = 0; i < samples.size(); ++i) moved[i] = result.transform.apply(samples[i]);
        const std::vector<raycast::ClosestPoint> cps = scene.closestPoints(moved);
        std::vector<Vec3> source = landmarkSource, target = landmarkTarget;
        std::vector<double> weights(landmarkSource.size(), options.landmarkWeight);
        std::vector<Vec3> closest;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            source.push_back(samples[i]);
            target.push_back(cps[i].point);
            weights.push_back(1.0);
            closest.push_back(cps[i].point);
        }
        result.transform = fitSimilarity(source, target, weights, fit);
        result.iterations = it + 1;
        double shift = std::numeric_limits<double>::infinity();
        if (previous.size() == closest.size()) {
            shift = 0.0;
            for (std::size_t i = 0; i < closest.size(); ++i) shift = std::max(shift, (closest[i] - previous[i]).norm());
        }
        previous = std::move(closest);
        if (shift < options.convergenceMm) break;
    }

    // Every layer at the closest point of each new vertex.
    std::vector<Vec3> moved(to.vertexCount());
    for (std::size_t v = 0; v < to.vertexCount(); ++v) moved[v] = result.transform.apply(to.positions[v]);
    const std::vector<raycast::ClosestPoint> cps = scene.closestPoints(moved);
    GrowthWeights& out = result.weights;
    out.vertexCount = to.vertexCount();
    for (const LandmarkWeights& l : fromWeights.layers) {
        int vertex = -1;
        if (const auto it = toLandmarks.find(l.landmark); it != toLandmarks.end()) {
            vertex = it->second;
        } else if (l.vertex >= 0) {
            double best = std::numeric_limits<double>::infinity();
            const Vec3& p = from.positions[static_cast<std::size_t>(l.vertex)];
            for (std::size_t v = 0; v < moved.size(); ++v)
                if (const double d = (moved[v] - p).squaredNorm(); d < best) {
                    best = d;
                    vertex = static_cast<int>(v);
                }
        }
        out.addLayers(l.landmark, vertex);
    }
    if (!fromWeights.noGrowth.empty()) out.noGrowth.assign(out.vertexCount, 0);
    std::size_t covered = 0;
    double sum2 = 0.0;
    for (std::size_t v = 0; v < to.vertexCount(); ++v) {
        const raycast::ClosestPoint& cp = cps[v];
        sum2 += cp.distance * cp.distance;
        result.residualMaxMm = std::max(result.residualMaxMm, cp.distance);
        if (!(cp.distance <= options.maxDistanceMm)) continue;
        ++covered;
        const Vec3i& f = from.faces[static_cast<std::size_t>(cp.face)];
        const int i = static_cast<int>(v);
        for (std::size_t k = 0; k < fromWeights.layers.size(); ++k) {
            out.layers[k].expansion.set(i, interpolate(fromWeights.layers[k].expansion, f, cp.barycentric));
            out.layers[k].shift.set(i, interpolate(fromWeights.layers[k].shift, f, cp.barycentric));
        }
        if (!fromWeights.noGrowth.empty()) {
            // The mask of the face corner nearest to the closest point.
            const double b0 = 1.0 - cp.barycentric.x() - cp.barycentric.y();
            const int corner = b0 >= cp.barycentric.x() && b0 >= cp.barycentric.y() ? 0
                               : cp.barycentric.x() >= cp.barycentric.y()           ? 1
                                                                                    : 2;
            out.noGrowth[v] = fromWeights.noGrowth[static_cast<std::size_t>(f[corner])];
        }
    }
    result.coverage = to.vertexCount() ? static_cast<double>(covered) / static_cast<double>(to.vertexCount()) : 0.0;
    result.residualRmsMm = to.vertexCount() ? std::sqrt(sum2 / static_cast<double>(to.vertexCount())) : 0.0;
    double l2 = 0.0;
    for (std::size_t i = 0; i < landmarkSource.size(); ++i)
        l2 += (result.transform.apply(landmarkSource[i]) - landmarkTarget[i]).squaredNorm();
    result.landmarkRmsMm = landmarkSource.empty() ? 0.0 : std::sqrt(l2 / static_cast<double>(landmarkSource.size()));
    return result;
}

}  // namespace likeness::growth

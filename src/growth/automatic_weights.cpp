#include "growth/automatic_weights.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"
#include "growth/geodesic_distance.h"

namespace likeness::growth {

double falloffWeight(Falloff falloff, double t) {
    if (t >= 1.0) return 0.0;
    t = std::max(t, 0.0);
    switch (falloff) {
        case Falloff::Wendland: return std::pow(1.0 - t, 4) * (4.0 * t + 1.0);
        case Falloff::Smooth: return 1.0 - t * t * (3.0 - 2.0 * t);
        case Falloff::Linear: return 1.0 - t;
        case Falloff::Gaussian: return std::exp(-4.5 * t * t);
        case Falloff::Inverse: return t > 1e-6 ? (1.0 - t) * (1.0 - t) / (t * t) : 1e12;
    }
    return 0.0;
}

GrowthWeights automaticWeights(const mesh::TriangleMesh& mesh, std::span<const GrowthLandmark> landmarks,
                               const AutoWeightOptions& options) {
    const std::size_t n = mesh.vertexCount();
    const GeodesicDistance geodesic(mesh);
    // Raw falloff of every landmark over the vertices it reaches.
    std::vector<std::vector<std::pair<int, double>>> raw(landmarks.size());
    tbb::parallel_for(std::size_t{0}, landmarks.size(), [&](std::size_t i) {
        const GrowthLandmark& l = landmarks[i];
        assert(l.vertex >= 0 && static_cast<std::size_t>(l.vertex) < n);
        const double radius = l.radiusMm.value_or(options.radiusMm);
        raw[i] = geodesic.from(l.vertex, radius);
        for (auto& [v, d] : raw[i]) d = falloffWeight(options.falloff, d / radius);
    });
    std::vector<double> total(n, 0.0);
    for (const auto& list : raw)
        for (const auto& [v, f] : list) total[static_cast<std::size_t>(v)] += f;

    GrowthWeights weights;
    weights.vertexCount = n;
    const double share = std::clamp(options.expansionShare, 0.0, 1.0);
    for (std::size_t i = 0; i < landmarks.size(); ++i) {
        LandmarkWeights& layers = weights.addLayers(landmarks[i].name, landmarks[i].vertex);
        for (const auto& [v, f] : raw[i]) {
            const double sum = total[static_cast<std::size_t>(v)];
            double w = f;
            if (options.normalisation == Normalisation::Everywhere) w = f / sum;
            if (options.normalisation == Normalisation::WhereOverlapping) w = f / std::max(1.0, sum);
            if (!(w >= options.minimumWeight)) continue;
            if (share > 0.0) layers.expansion.set(v, static_cast<float>(share * w));
            if (share < 1.0) layers.shift.set(v, static_cast<float>((1.0 - share) * w));
        }
    }
    return weights;
}

std::string falloffName(Falloff falloff) {
    switch (falloff) {
        case Falloff::Wendland: return "wendland";
        case Falloff::Smooth: return "smooth";
        case Falloff::Linear: return "linear";
        case Falloff::Gaussian: return "gaussian";
        case Falloff::Inverse: return "inverse";
    }
    return "?";
}

Falloff parseFalloff(const std::string& name, const std::string& context) {
    for (Falloff f : {Falloff::Wendland, Falloff::Smooth, Falloff::Linear, Falloff::Gaussian, Falloff::Inverse})
        if (falloffName(f) == name) return f;
    throw Error(context + ": falloff must be wendland, smooth, linear, gaussian or inverse (got \"" + name + "\")");
}

}  // namespace likeness::growth

#include "document/growth_colours.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace likeness::document {
namespace {

mesh::Rgb8 mix(const mesh::Rgb8& a, const mesh::Rgb8& b, double t) {
    mesh::Rgb8 out;
    for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>(std::lround(a[k] + (b[k] - a[k]) * t));
    return out;
}

}  // namespace

mesh::Rgb8 weightColour(float weight) {
    static const std::array<mesh::Rgb8, 6> stops{
        {kUnweightedColour, {40, 80, 220}, {30, 190, 230}, {60, 200, 80}, {240, 220, 40}, {225, 40, 30}}};
    const double w = std::clamp(static_cast<double>(weight), 0.0, 1.0) * (stops.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(w), stops.size() - 2);
    return mix(stops[i], stops[i + 1], w - static_cast<double>(i));
}

mesh::Rgb8 landmarkColour(std::size_t index) {
    // HSV with the hue a golden angle further for each landmark, saturation 0.75, value 0.92.
    const double h = std::fmod(static_cast<double>(index) * 137.507764, 360.0) / 60.0;
    const double s = 0.75, v = 0.92, c = v * s;
    const double x = c * (1 - std::abs(std::fmod(h, 2.0) - 1));
    std::array<double, 3> rgb{};
    switch (static_cast<int>(h)) {
        case 0:
            rgb = {c, x, 0};
            break;
        case 1:
            rgb = {x, c, 0};
            break;
        case 2:
            rgb = {0, c, x};
            break;
        case 3:
            rgb = {0, x, c};
            break;
        case 4:
            rgb = {x, 0, c};
            break;
        default:
            rgb = {c, 0, x};
            break;
    }
    mesh::Rgb8 out;
    for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>(std::lround(255.0 * (rgb[k] + v - c)));
    return out;
}

std::vector<mesh::Rgb8> layerColours(const growth::SparseWeights& layer) {
    std::vector<mesh::Rgb8> colours(layer.vertexCount(), kUnweightedColour);
    layer.forEach([&](int v, float w) { colours[static_cast<std::size_t>(v)] = weightColour(w); });
    return colours;
}

std::vector<mesh::Rgb8> influenceColours(const growth::GrowthWeights& weights) {
    std::vector<float> best(weights.vertexCount, 0.0f);
    std::vector<int> owner(weights.vertexCount, -1);
    for (std::size_t i = 0; i < weights.layers.size(); ++i) {
        std::vector<float> sum(weights.vertexCount, 0.0f);
        weights.layers[i].expansion.forEach([&](int v, float w) { sum[static_cast<std::size_t>(v)] += std::abs(w); });
        weights.layers[i].shift.forEach([&](int v, float w) { sum[static_cast<std::size_t>(v)] += std::abs(w); });
        for (std::size_t v = 0; v < sum.size(); ++v)
            if (sum[v] > best[v]) best[v] = sum[v], owner[v] = static_cast<int>(i);
    }
    std::vector<mesh::Rgb8> colours(weights.vertexCount, kUnweightedColour);
    for (std::size_t v = 0; v < colours.size(); ++v)
        if (owner[v] >= 0)
            colours[v] = mix(kUnweightedColour, landmarkColour(static_cast<std::size_t>(owner[v])),
                             std::clamp(0.35 + 0.65 * best[v], 0.0, 1.0));
    return colours;
}

}  // namespace likeness::document

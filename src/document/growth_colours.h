#pragma once
// Vertex colours of the Growth workspace (Krayola, seed 002 Figure 5): the colour ramp of one weight layer,
// each vertex coloured by the landmark that dominates it, and a distinct colour per landmark. Plain data for
// the view; no GL.

#include <vector>

#include "growth/growth_weights.h"
#include "mesh/triangle_mesh.h"

namespace likeness::document {

// Where no landmark reaches: a neutral bone grey.
inline constexpr mesh::Rgb8 kUnweightedColour{196, 192, 182};

// A weight on the ramp: 0 bone grey, then blue, cyan, green, yellow, red at 1 (clamped to 0..1).
mesh::Rgb8 weightColour(float weight);
// A distinct, saturated colour for landmark `index` (hues a golden angle apart).
mesh::Rgb8 landmarkColour(std::size_t index);

// #V colours of `layer` on the ramp.
std::vector<mesh::Rgb8> layerColours(const growth::SparseWeights& layer);
// #V colours: each vertex in the colour of the landmark with the largest |E| + |S| there, blended towards
// grey as that weight falls below 1 (grey where no landmark reaches). `weights.layers[i]` gets
// landmarkColour(i).
std::vector<mesh::Rgb8> influenceColours(const growth::GrowthWeights& weights);

}  // namespace likeness::document

#pragma once
// The weights sidecar: JSON, "format": "likeness-growth-weights/1", saved next to the growth landmarks.
// Each layer keeps only its non-zero weights as two base64 strings (RFC 4648):
//   {"format", "vertex_count", "mesh"?, "no_growth"?: <vertex list>,
//    "layers": [{"landmark", "vertex", "expansion": <layer>, "shift": <layer>}]}
//   <layer>       = {"count": n, "vertices": <vertex list>, "weights": base64 of n float32 little-endian}
//   <vertex list> = base64 of ascending vertex indices as gaps (first index, then differences) in LEB128
//                   varints (7 bits a byte, low bits first, high bit set on all but the last byte).
// About 5-6 bytes per weight before base64 (4/3).

#include <string>

#include "growth/growth_weights.h"

namespace likeness::growth {

// Reads and checks the file: vertex indices ascending and below vertex_count, finite weights, counts
// that match. Throws Error naming the file, the layer and the field.
GrowthWeights readGrowthWeights(const std::string& path);

// Saves atomically. `mesh` (optional) names the mesh the weights belong to.
void writeGrowthWeights(const std::string& path, const GrowthWeights& weights, const std::string& mesh = {});

}  // namespace likeness::growth

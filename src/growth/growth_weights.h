#pragma once
// The weights of a growth model: per landmark an expansion layer E(v,l) and a shift layer S(v,l)
// (seed 002 eq. 1-3, painted with Krayola), and a mask of vertices that never grow (teeth, seed 002
// Figure 4).

#include <cstdint>
#include <string>
#include <vector>

#include "growth/sparse_weights.h"

namespace likeness::growth {

struct LandmarkWeights {
    std::string landmark;  // the growth landmark's name
    int vertex = -1;       // its vertex on the mesh the weights belong to (used by Transfer Weights)
    SparseWeights expansion;
    SparseWeights shift;
};

struct GrowthWeights {
    std::size_t vertexCount = 0;
    std::vector<LandmarkWeights> layers;  // one per landmark
    std::vector<std::uint8_t> noGrowth;   // #V flags (1: never moves), or empty for none

    // An empty layer pair for `landmark` sized to vertexCount; returns it.
    LandmarkWeights& addLayers(const std::string& landmark, int vertex);
    // The layers of `landmark`, or null.
    const LandmarkWeights* find(const std::string& landmark) const;
    LandmarkWeights* find(const std::string& landmark);
    bool masked(int v) const { return !noGrowth.empty() && noGrowth[static_cast<std::size_t>(v)] != 0; }
};

}  // namespace likeness::growth

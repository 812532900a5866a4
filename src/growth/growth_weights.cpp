#include "growth/growth_weights.h"

namespace likeness::growth {

LandmarkWeights& GrowthWeights::addLayers(const std::string& landmark, int vertex) {
    layers.push_back({landmark, vertex, SparseWeights(vertexCount), SparseWeights(vertexCount)});
    return layers.back();
}

const LandmarkWeights* GrowthWeights::find(const std::string& landmark) const {
    for (const LandmarkWeights& l : layers)
        if (l.landmark == landmark) return &l;
    return nullptr;
}

LandmarkWeights* GrowthWeights::find(const std::string& landmark) {
    return const_cast<LandmarkWeights*>(static_cast<const GrowthWeights&>(*this).find(landmark));
}

}  // namespace likeness::growth

#include "growth/sparse_weights.h"

#include <cassert>

namespace likeness::growth {

SparseWeights::SparseWeights(std::size_t vertexCount)
    : vertexCount_(vertexCount), blockOf_((vertexCount + kBlock - 1) / kBlock, -1) {}

void SparseWeights::set(int v, float weight) {
    assert(v >= 0 && static_cast<std::size_t>(v) < vertexCount_);
    int& b = blockOf_[static_cast<std::size_t>(v) / kBlock];
    if (b < 0) {
        if (weight == 0.0f) return;
        b = static_cast<int>(blocks_.size());
        blocks_.emplace_back();
        blocks_.back().fill(0.0f);
    }
    blocks_[b][static_cast<std::size_t>(v) % kBlock] = weight;
}

std::size_t SparseWeights::nonZeroCount() const {
    std::size_t n = 0;
    for (const auto& block : blocks_)
        for (float w : block) n += w != 0.0f;
    return n;
}

void SparseWeights::compact() {
    std::vector<std::array<float, kBlock>> kept;
    for (int& b : blockOf_) {
        if (b < 0) continue;
        bool any = false;
        for (float w : blocks_[b]) any |= w != 0.0f;
        if (!any) {
            b = -1;
            continue;
        }
        kept.push_back(blocks_[b]);
        b = static_cast<int>(kept.size()) - 1;
    }
    blocks_ = std::move(kept);
}

void SparseWeights::clear() {
    blockOf_.assign(blockOf_.size(), -1);
    blocks_.clear();
}

}  // namespace likeness::growth

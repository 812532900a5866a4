#pragma once
// One weight layer over a mesh's vertices (a landmark's expansion E(v,l) or shift S(v,l), seed 002
// eq. 1-3), stored sparsely: vertices are grouped in blocks of 64 and only blocks holding a non-zero
// weight are kept. Reading or writing one vertex is O(1), which the brush needs; walking the layer visits
// the kept blocks only, which growing needs.

#include <array>
#include <cstdint>
#include <vector>

namespace likeness::growth {

class SparseWeights {
  public:
    static constexpr int kBlock = 64;

    explicit SparseWeights(std::size_t vertexCount = 0);

    std::size_t vertexCount() const { return vertexCount_; }
    // The weight of vertex v (0 where none is stored); v < vertexCount().
    float get(int v) const {
        const int b = blockOf_[static_cast<std::size_t>(v) / kBlock];
        return b < 0 ? 0.0f : blocks_[b][static_cast<std::size_t>(v) % kBlock];
    }
    // Sets the weight of vertex v; a zero weight allocates nothing.
    void set(int v, float weight);
    // Number of vertices with a non-zero weight. O(kept blocks).
    std::size_t nonZeroCount() const;
    // Number of kept blocks (memory: 256 bytes each, plus 4 bytes per 64 vertices).
    std::size_t blockCount() const { return blocks_.size(); }
    // Calls f(vertex, weight) for every non-zero weight in ascending vertex order.
    template <class F>
    void forEach(F&& f) const {
        for (std::size_t i = 0; i < blockOf_.size(); ++i) {
            const int b = blockOf_[i];
            if (b < 0) continue;
            const std::array<float, kBlock>& block = blocks_[b];
            const std::size_t base = i * kBlock;
            for (int k = 0; k < kBlock; ++k)
                if (block[k] != 0.0f) f(static_cast<int>(base + k), block[k]);
        }
    }
    // Drops blocks that hold only zeros (after erasing).
    void compact();
    // Removes every weight.
    void clear();

  private:
    std::size_t vertexCount_ = 0;
    std::vector<int> blockOf_;  // per block of 64 vertices: index into blocks_, or -1
    std::vector<std::array<float, kBlock>> blocks_;
};

}  // namespace likeness::growth

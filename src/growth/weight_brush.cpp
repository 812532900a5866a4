#include "growth/weight_brush.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace likeness::growth {
namespace {

constexpr int kBits = 21;  // per axis in a cell key
constexpr std::int64_t kMaxCell = (std::int64_t{1} << kBits) - 1;

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x) | static_cast<std::uint64_t>(y) << kBits |
           static_cast<std::uint64_t>(z) << (2 * kBits);
}

double falloff(BrushFalloff f, double t) {
    switch (f) {
        case BrushFalloff::Constant:
            return 1.0;
        case BrushFalloff::Linear:
            return 1.0 - t;
        case BrushFalloff::Smooth:
            return 1.0 - t * t * (3.0 - 2.0 * t);
    }
    return 0.0;
}

}  // namespace

WeightBrush::WeightBrush(const mesh::TriangleMesh& mesh) : mesh_(mesh), adjacency_(mesh::vertexAdjacency(mesh)) {
    const mesh::AxisBox box = mesh.bounds();
    if (box.empty()) return;
    origin_ = box.min;
    // Cells of about four mean edge lengths, and never more than 2^21 per axis.
    double edges = 0.0;
    std::size_t count = 0;
    for (const Vec3i& f : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            edges += (mesh.positions[static_cast<std::size_t>(f[k])] -
                      mesh.positions[static_cast<std::size_t>(f[(k + 1) % 3])])
                         .norm();
            ++count;
        }
    cell_ = count ? 4.0 * edges / static_cast<double>(count) : 1.0;
    cell_ = std::max({cell_, box.size().maxCoeff() / static_cast<double>(kMaxCell), 1e-9});
    std::vector<std::pair<std::uint64_t, int>> keyed(mesh.vertexCount());
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        const Vec3 c = ((mesh.positions[v] - origin_) / cell_).array().floor();
        keyed[v] = {cellKey(static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()),
                            static_cast<std::int64_t>(c.z())),
                    static_cast<int>(v)};
    }
    std::sort(keyed.begin(), keyed.end());
    cellVertices_.reserve(keyed.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) {
        if (i == 0 || keyed[i].first != keyed[i - 1].first) {
            cellKeys_.push_back(keyed[i].first);
            cellStart_.push_back(static_cast<int>(i));
        }
        cellVertices_.push_back(keyed[i].second);
    }
    cellStart_.push_back(static_cast<int>(keyed.size()));
}

std::vector<int> WeightBrush::verticesWithin(const Vec3& center, double radius) const {
    std::vector<int> out;
    if (cellKeys_.empty() || !(radius > 0.0)) return out;
    const Vec3 lo = ((center - origin_).array() - radius) / cell_;
    const Vec3 hi = ((center - origin_).array() + radius) / cell_;
    const auto clampCell = [](double c) {
        return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(c)), 0, kMaxCell);
    };
    const double r2 = radius * radius;
    for (std::int64_t z = clampCell(lo.z()); z <= clampCell(hi.z()); ++z)
        for (std::int64_t y = clampCell(lo.y()); y <= clampCell(hi.y()); ++y) {
            // Cells of one (y, z) row are contiguous in key order: one search, then walk along x.
            const std::uint64_t first = cellKey(clampCell(lo.x()), y, z), last = cellKey(clampCell(hi.x()), y, z);
            for (auto it = std::lower_bound(cellKeys_.begin(), cellKeys_.end(), first);
                 it != cellKeys_.end() && *it <= last; ++it) {
                const auto c = static_cast<std::size_t>(it - cellKeys_.begin());
                for (int i = cellStart_[c]; i < cellStart_[c + 1]; ++i) {
                    const int v = cellVertices_[static_cast<std::size_t>(i)];
                    if ((mesh_.positions[static_cast<std::size_t>(v)] - center).squaredNorm() <= r2) out.push_back(v);
                }
            }
        }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<WeightChange> WeightBrush::apply(SparseWeights& layer, const BrushDab& dab) const {
    assert(layer.vertexCount() == mesh_.vertexCount());
    const std::vector<int> inside = verticesWithin(dab.center, dab.radiusMm);
    const double strength = std::clamp(dab.strength, 0.0, 1.0);
    std::vector<WeightChange> changes;
    changes.reserve(inside.size());
    // All new values from the old ones first (smoothing reads neighbours), then written.
    for (int v : inside) {
        const double t = (mesh_.positions[static_cast<std::size_t>(v)] - dab.center).norm() / dab.radiusMm;
        const double amount = strength * falloff(dab.falloff, std::min(t, 1.0));
        const double w = layer.get(v);
        double next = w;
        switch (dab.mode) {
            // Up to 1 and down to 0, but a weight already beyond (moving least squares makes some) is not
            // pulled back by a stroke that goes the other way.
            case BrushMode::Add:
                next = std::min(std::max(1.0, w), w + amount);
                break;
            case BrushMode::Subtract:
                next = std::max(std::min(0.0, w), w - amount);
                break;
            case BrushMode::Erase:
                next = w * (1.0 - amount);
                break;
            case BrushMode::Smooth: {
                const auto ring = adjacency_.of(v);
                if (ring.empty()) break;
                double mean = 0.0;
                for (int u : ring) mean += layer.get(u);
                mean /= static_cast<double>(ring.size());
                next = w + amount * (mean - w);
                break;
            }
        }
        const auto after = static_cast<float>(next);
        if (after != layer.get(v)) changes.push_back({v, layer.get(v), after});
    }
    for (const WeightChange& c : changes) layer.set(c.vertex, c.after);
    return changes;
}

void WeightBrush::undo(SparseWeights& layer, std::span<const WeightChange> changes) {
    for (auto it = changes.rbegin(); it != changes.rend(); ++it) layer.set(it->vertex, it->before);
}

}  // namespace likeness::growth

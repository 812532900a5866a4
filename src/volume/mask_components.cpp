#include "volume/mask_components.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <numeric>

namespace likeness::volume {
namespace {

int findRoot(std::vector<int>& parent, int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
}

void join(std::vector<int>& parent, int a, int b) {
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent[a] = b;  // the root is the run that comes first, so component order follows voxel order
}

}  // namespace

MaskComponents labelComponents(const VoxelMask& mask) {
    const int nx = mask.dims.x(), ny = mask.dims.y(), nz = mask.dims.z();
    const std::size_t rows = static_cast<std::size_t>(ny) * nz;
    MaskComponents out;
    if (rows == 0 || nx == 0) return out;

    // Runs of each z-slab in parallel, then concatenated in row order.
    const int slabCount = std::clamp(nz / 4, 1, 64);
    std::vector<std::vector<MaskComponents::Run>> slabRuns(slabCount);
    tbb::parallel_for(0, slabCount, [&](int s) {
        const int k0 = nz * s / slabCount, k1 = nz * (s + 1) / slabCount;
        std::vector<MaskComponents::Run>& runs = slabRuns[s];
        for (std::size_t row = static_cast<std::size_t>(k0) * ny; row < static_cast<std::size_t>(k1) * ny; ++row) {
            const std::uint8_t* line = mask.inside.data() + row * nx;
            int i = 0;
            while (i < nx) {
                if (!line[i]) {
                    const void* next = std::memchr(line + i, 1, static_cast<std::size_t>(nx - i));
                    if (!next) break;
                    i = static_cast<int>(static_cast<const std::uint8_t*>(next) - line);
                }
                const int begin = i;
                while (i < nx && line[i]) ++i;
                runs.push_back({static_cast<std::uint32_t>(row), begin, i, 0});
            }
        }
    });
    std::size_t total = 0;
    for (const auto& r : slabRuns) total += r.size();
    out.runs.reserve(total);
    for (auto& r : slabRuns) {
        out.runs.insert(out.runs.end(), r.begin(), r.end());
        std::vector<MaskComponents::Run>().swap(r);
    }
    std::vector<MaskComponents::Run>& runs = out.runs;

    // First run of each row.
    std::vector<std::uint32_t> rowStart(rows + 1, 0);
    for (const auto& r : runs) ++rowStart[r.row + 1];
    for (std::size_t q = 0; q < rows; ++q) rowStart[q + 1] += rowStart[q];

    std::vector<int> parent(runs.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t row = 0; row < rows; ++row) {
        const int j = static_cast<int>(row % ny), k = static_cast<int>(row / ny);
        // Earlier rows touching this one: (j-1, k), (j-1..j+1, k-1).
        const int neighbours[4][2] = {{j - 1, k}, {j - 1, k - 1}, {j, k - 1}, {j + 1, k - 1}};
        for (const auto& nb : neighbours) {
            if (nb[0] < 0 || nb[0] >= ny || nb[1] < 0) continue;
            const std::size_t other = static_cast<std::size_t>(nb[1]) * ny + nb[0];
            std::uint32_t a = rowStart[row], b = rowStart[other];
            const std::uint32_t aEnd = rowStart[row + 1], bEnd = rowStart[other + 1];
            while (a < aEnd && b < bEnd) {  // both sorted by i: merge, joining overlaps widened by one
                if (runs[a].begin <= runs[b].end && runs[b].begin <= runs[a].end)
                    join(parent, static_cast<int>(a), static_cast<int>(b));
                if (runs[a].end < runs[b].end)
                    ++a;
                else
                    ++b;
            }
        }
    }
    std::vector<int> id(runs.size(), -1);
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const int root = findRoot(parent, static_cast<int>(r));
        if (id[root] < 0) {
            id[root] = static_cast<int>(out.sizes.size());
            out.sizes.push_back(0);
        }
        runs[r].component = id[root];
        out.sizes[id[root]] += static_cast<std::size_t>(runs[r].end - runs[r].begin);
    }
    return out;
}

void keepComponents(VoxelMask& mask, const MaskComponents& components, const std::vector<char>& keep) {
    const std::size_t nx = static_cast<std::size_t>(mask.dims.x());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, components.runs.size(), 4096),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t r = range.begin(); r != range.end(); ++r) {
                              const auto& run = components.runs[r];
                              if (keep[run.component]) continue;
                              std::fill_n(mask.inside.begin() + static_cast<std::ptrdiff_t>(run.row * nx + run.begin),
                                          run.end - run.begin, std::uint8_t{0});
                          }
                      });
}

std::vector<std::size_t> countInComponents(const MaskComponents& components, const VoxelMask& other) {
    std::vector<std::size_t> counts(components.sizes.size(), 0);
    const std::size_t nx = static_cast<std::size_t>(other.dims.x());
    for (const auto& run : components.runs) {
        const std::uint8_t* line = other.inside.data() + run.row * nx;
        std::size_t c = 0;
        for (int i = run.begin; i < run.end; ++i) c += line[i];
        counts[run.component] += c;
    }
    return counts;
}

}  // namespace likeness::volume

// Cuboid erosion and dilation are separable: each axis pass computes, per voxel, the distance (in
// voxels, saturating at 255) to the nearest voxel of the target value along that axis, by a forward
// and a backward sweep; erosion keeps d(outside) > w, dilation sets d(inside) <= w.

#include "volume/mask_morphology.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace likeness::volume {
namespace {

using Byte = std::uint8_t;

// One axis pass in place over `data` (dims n). `erode`: voxel stays iff no outside voxel (or the
// border) lies within w along the axis; otherwise voxel is set iff an inside voxel lies within w.
void axisPass(std::vector<Byte>& data, const Vec3i& n, int axis, int w, bool erode) {
    if (w <= 0) return;
    const std::size_t nx = n.x(), ny = n.y(), nz = n.z();
    const Byte target = erode ? 0 : 1;
    const Byte start = erode ? 0 : 255;  // distance carried in from beyond the border
    // Lines along `axis`: their count, length and stride; lines are processed in contiguous
    // bundles (a row of x for axis 1 and 2) so the sweeps vectorise.
    if (axis == 0) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ny * nz, 256),
                          [&](const tbb::blocked_range<std::size_t>& rows) {
                              std::vector<Byte> fwd(nx);
                              for (std::size_t row = rows.begin(); row != rows.end(); ++row) {
                                  Byte* line = data.data() + row * nx;
                                  Byte d = start;
                                  for (std::size_t i = 0; i < nx; ++i)
                                      fwd[i] = d = line[i] == target ? 0 : static_cast<Byte>(std::min(d + 1, 255));
                                  d = start;
                                  for (std::size_t i = nx; i-- > 0;) {
                                      d = line[i] == target ? 0 : static_cast<Byte>(std::min(d + 1, 255));
                                      const int nearest = std::min(d, fwd[i]);
                                      line[i] = erode ? nearest > w : nearest <= w;
                                  }
                              }
                          });
        return;
    }
    // axis 1: within each k-plane, sweep rows j; axis 2: sweep planes k. A "bundle" is nx (axis 1)
    // or nx*ny (axis 2) contiguous voxels; stride between consecutive positions along the axis.
    const std::size_t bundle = axis == 1 ? nx : nx * ny;
    const std::size_t length = axis == 1 ? ny : nz;
    const std::size_t groups = axis == 1 ? nz : 1;
    const std::size_t chunk = 4096;
    const std::size_t chunks = (bundle + chunk - 1) / chunk;
    tbb::parallel_for(std::size_t{0}, groups * chunks, [&](std::size_t task) {
        const std::size_t g = task / chunks, c0 = (task % chunks) * chunk, c1 = std::min(bundle, c0 + chunk);
        const std::size_t width = c1 - c0;
        Byte* base = data.data() + g * bundle * length + c0;
        std::vector<Byte> fwd(width * length), d(width);
        std::fill(d.begin(), d.end(), start);
        for (std::size_t t = 0; t < length; ++t) {
            const Byte* in = base + t * bundle;
            Byte* f = fwd.data() + t * width;
            for (std::size_t x = 0; x < width; ++x)
                f[x] = d[x] = in[x] == target ? 0 : static_cast<Byte>(std::min(d[x] + 1, 255));
        }
        std::fill(d.begin(), d.end(), start);
        for (std::size_t t = length; t-- > 0;) {
            Byte* io = base + t * bundle;
            const Byte* f = fwd.data() + t * width;
            for (std::size_t x = 0; x < width; ++x) {
                d[x] = io[x] == target ? 0 : static_cast<Byte>(std::min(d[x] + 1, 255));
                const int nearest = std::min(d[x], f[x]);
                io[x] = erode ? nearest > w : nearest <= w;
            }
        }
    });
}

VoxelMask filtered(const VoxelMask& mask, const Vec3i& w, bool erode) {
    VoxelMask out = mask;
    for (int axis = 0; axis < 3; ++axis) axisPass(out.inside, out.dims, axis, std::min(w[axis], 254), erode);
    return out;
}

// Marks (value 2) every voxel with inside == 0 reachable from the seeds through outside voxels by
// `neighbours` (which visits the in-grid neighbours of a voxel). Breadth-first with a queue.
template <class Seeds, class Neighbours>
void floodOutside(Byte* m, Seeds seeds, Neighbours neighbours) {
    std::vector<std::size_t> queue;
    seeds([&](std::size_t q) {
        if (m[q] == 0) {
            m[q] = 2;
            queue.push_back(q);
        }
    });
    for (std::size_t head = 0; head < queue.size(); ++head)
        neighbours(queue[head], [&](std::size_t r) {
            if (m[r] == 0) {
                m[r] = 2;
                queue.push_back(r);
            }
        });
}

// 0 (cavity) -> 1, 2 (outside) -> 0; returns the cavity voxels.
std::size_t settle(Byte* m, std::size_t n) {
    std::size_t filled = 0;
    for (std::size_t q = 0; q < n; ++q) {
        filled += m[q] == 0;
        m[q] = m[q] != 2;
    }
    return filled;
}

// Squared distance (mm^2) from every voxel to the nearest voxel with value `target`; with
// `borderIsTarget` the layer just beyond the grid counts as such voxels too.
std::vector<float> squaredDistance(const VoxelMask& mask, const Vec3& spacing, Byte target, bool borderIsTarget) {
    const Vec3i n = mask.dims;
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> d(mask.inside.size());
    for (std::size_t q = 0; q < d.size(); ++q) d[q] = mask.inside[q] == target ? 0.0f : inf;
    const std::size_t stride[3] = {1, static_cast<std::size_t>(n.x()), static_cast<std::size_t>(n.x()) * n.y()};
    for (int axis = 0; axis < 3; ++axis) {
        const int len = n[axis];
        const double w2 = spacing[axis] * spacing[axis];
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        const std::size_t lines = static_cast<std::size_t>(n[a1]) * n[a2];
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lines, 64), [&](const tbb::blocked_range<std::size_t>& r) {
            // Sample points of the line (index, value), the lower envelope's parabolas v and bounds z.
            std::vector<double> f(len + 2), pos(len + 2), z(len + 3), out(len);
            std::vector<int> v(len + 2);
            for (std::size_t line = r.begin(); line != r.end(); ++line) {
                const std::size_t base = (line % n[a1]) * stride[a1] + (line / n[a1]) * stride[a2];
                int count = 0;
                if (borderIsTarget) pos[count] = -1, f[count++] = 0.0;
                for (int i = 0; i < len; ++i) {
                    const float value = d[base + i * stride[axis]];
                    if (value != inf) pos[count] = i, f[count++] = value;
                }
                if (borderIsTarget) pos[count] = len, f[count++] = 0.0;
                if (count == 0) continue;  // stays infinite
                int k = 0;
                v[0] = 0;
                z[0] = -inf;
                z[1] = inf;
                const auto meet = [&](int q, int p) {  // where parabolas q and p cross (pos[q] > pos[p])
                    return ((f[q] + w2 * pos[q] * pos[q]) - (f[p] + w2 * pos[p] * pos[p])) /
                           (2.0 * w2 * (pos[q] - pos[p]));
                };
                for (int q = 1; q < count; ++q) {
                    double s = meet(q, v[k]);
                    while (s <= z[k]) s = meet(q, v[--k]);  // z[0] = -inf stops it
                    v[++k] = q;
                    z[k] = s;
                    z[k + 1] = inf;
                }
                k = 0;
                for (int i = 0; i < len; ++i) {
                    while (z[k + 1] < i) ++k;
                    const double dx = i - pos[v[k]];
                    out[i] = w2 * dx * dx + f[v[k]];
                }
                for (int i = 0; i < len; ++i) d[base + i * stride[axis]] = static_cast<float>(out[i]);
            }
        });
    }
    return d;
}

}  // namespace

VoxelMask erodeBall(const VoxelMask& mask, const Vec3& spacing, double radiusMm) {
    const std::vector<float> d = squaredDistance(mask, spacing, 0, true);
    VoxelMask out{mask.dims, std::vector<Byte>(mask.inside.size())};
    const float r2 = static_cast<float>(radiusMm * radiusMm);
    for (std::size_t q = 0; q < d.size(); ++q) out.inside[q] = d[q] > r2;
    return out;
}

VoxelMask dilateBall(const VoxelMask& mask, const Vec3& spacing, double radiusMm) {
    const std::vector<float> d = squaredDistance(mask, spacing, 1, false);
    VoxelMask out{mask.dims, std::vector<Byte>(mask.inside.size())};
    const float r2 = static_cast<float>(radiusMm * radiusMm);
    for (std::size_t q = 0; q < d.size(); ++q) out.inside[q] = d[q] <= r2;
    return out;
}

Vec3i cuboidHalfWidths(const Vec3& spacing, double radiusMm) {
    Vec3i w;
    for (int a = 0; a < 3; ++a) w[a] = std::clamp(static_cast<int>(std::lround(radiusMm / spacing[a])), 0, 254);
    return w;
}

VoxelMask erodeMask(const VoxelMask& mask, const Vec3i& w) {
    return filtered(mask, w, true);
}

VoxelMask dilateMask(const VoxelMask& mask, const Vec3i& w) {
    return filtered(mask, w, false);
}

std::size_t fillHoles(VoxelMask& mask) {
    const int nx = mask.dims.x(), ny = mask.dims.y(), nz = mask.dims.z();
    if (mask.inside.empty()) return 0;
    Byte* m = mask.inside.data();
    const std::size_t sx = 1, sy = nx, sz = static_cast<std::size_t>(nx) * ny;
    floodOutside(
        m,
        [&](auto visit) {
            for (int k = 0; k < nz; ++k)
                for (int j = 0; j < ny; ++j)
                    for (int i = 0; i < nx; ++i)
                        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1)
                            visit(k * sz + j * sy + i);
                        else if (j > 0 && j < ny - 1 && k > 0 && k < nz - 1 && i == 1)
                            i = nx - 2;  // skip the interior of the row
        },
        [&](std::size_t q, auto visit) {
            const int i = static_cast<int>(q % nx), j = static_cast<int>((q / nx) % ny), k = static_cast<int>(q / sz);
            if (i > 0) visit(q - sx);
            if (i + 1 < nx) visit(q + sx);
            if (j > 0) visit(q - sy);
            if (j + 1 < ny) visit(q + sy);
            if (k > 0) visit(q - sz);
            if (k + 1 < nz) visit(q + sz);
        });
    return settle(m, mask.inside.size());
}

std::size_t fillSliceHoles(VoxelMask& mask) {
    const int nx = mask.dims.x(), ny = mask.dims.y(), nz = mask.dims.z();
    const std::size_t plane = static_cast<std::size_t>(nx) * ny;
    std::vector<std::size_t> filled(nz, 0);
    tbb::parallel_for(0, nz, [&](int k) {
        Byte* m = mask.inside.data() + k * plane;
        floodOutside(
            m,
            [&](auto visit) {
                for (int i = 0; i < nx; ++i) {
                    visit(i);
                    visit((ny - 1) * static_cast<std::size_t>(nx) + i);
                }
                for (int j = 0; j < ny; ++j) {
                    visit(static_cast<std::size_t>(j) * nx);
                    visit(static_cast<std::size_t>(j) * nx + nx - 1);
                }
            },
            [&](std::size_t q, auto visit) {
                const int i = static_cast<int>(q % nx), j = static_cast<int>(q / nx);
                if (i > 0) visit(q - 1);
                if (i + 1 < nx) visit(q + 1);
                if (j > 0) visit(q - nx);
                if (j + 1 < ny) visit(q + nx);
            });
        filled[k] = settle(m, plane);
    });
    std::size_t total = 0;
    for (std::size_t f : filled) total += f;
    return total;
}

}  // namespace likeness::volume

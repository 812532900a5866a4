// Marching tetrahedra: A. Doi and A. Koide, "An efficient method of triangulating equi-valued
// surfaces by using tetrahedral cells", IEICE Trans. E74(1), 1991. Each cube is cut into the six
// Kuhn (Freudenthal) tetrahedra (0, e_a, e_a + e_b, 1) for the permutations (a, b, c) of the axes;
// the split is translation invariant, so shared faces are cut identically by both cubes. On a tet
// edge (p, q) with f(p) >= iso > f(q) the vertex is p + t (q - p), t = (iso - f(p)) / (f(q) - f(p)).
// Every tet edge joins a grid point g to g + d, d in {x, y, z, xy, xz, yz, xyz}: vertices are keyed
// by (g, d) in per-plane index arrays, so each crossed edge gets exactly one vertex.

#include "volume/extract_isosurface.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "core/huge_pages.h"

namespace likeness::volume {
namespace {

// ===== case tables

// Cube corner c = x + 2y + 4z. Tets listed with positive orientation in index space.
struct TetTables {
    std::array<std::array<int, 4>, 6> tets{};
    // For a 4-bit inside mask of a tet: up to two triangles, each three (tet vertex a, tet vertex b) edges.
    struct Case {
        int triangleCount = 0;
        std::array<std::array<std::array<int, 2>, 3>, 2> triangles{};
    };
    std::array<Case, 16> cases{};

    TetTables() {
        const int axes[6][3] = {{1, 2, 4}, {2, 4, 1}, {4, 1, 2}, {2, 1, 4}, {1, 4, 2}, {4, 2, 1}};  // even, then odd
        for (int t = 0; t < 6; ++t) {
            const int a = axes[t][0], b = axes[t][1];
            tets[t] = t < 3 ? std::array<int, 4>{0, a, a | b, 7} : std::array<int, 4>{0, a | b, a, 7};
        }
        std::array<int, 4> perm = {0, 1, 2, 3};
        std::vector<std::array<int, 4>> even;
        do {
            int inversions = 0;
            for (int i = 0; i < 4; ++i)
                for (int j = i + 1; j < 4; ++j) inversions += perm[i] > perm[j];
            if (inversions % 2 == 0) even.push_back(perm);
        } while (std::next_permutation(perm.begin(), perm.end()));
        for (int mask = 1; mask < 15; ++mask) {
            auto in = [&](int v) { return (mask >> v) & 1; };
            const int count = in(0) + in(1) + in(2) + in(3);
            Case& c = cases[mask];
            for (const auto& p : even) {
                auto e = [&](int u, int v) { return std::array<int, 2>{p[u], p[v]}; };
                if (count == 1 && in(p[0])) {
                    c.triangleCount = 1;
                    c.triangles[0] = {e(0, 1), e(0, 2), e(0, 3)};
                } else if (count == 3 && !in(p[0])) {
                    c.triangleCount = 1;
                    c.triangles[0] = {e(0, 1), e(0, 3), e(0, 2)};
                } else if (count == 2 && in(p[0]) && in(p[1])) {
                    c.triangleCount = 2;
                    c.triangles[0] = {e(0, 2), e(0, 3), e(1, 3)};
                    c.triangles[1] = {e(0, 2), e(1, 3), e(1, 2)};
                } else {
                    continue;
                }
                break;
            }
        }
    }
};

const TetTables& tables() {
    static const TetTables t;
    return t;
}

// Direction code of an edge inside its plane array (x, y, xy) or cross array (z, xz, yz, xyz).
constexpr int kPlaneCode[4] = {-1, 0, 1, 2};                 // by direction bits 1, 2, 3
constexpr int kCrossCode[8] = {-1, -1, -1, -1, 0, 1, 2, 3};  // by direction bits 4..7

// A slab's vertices, except those of its last plane, which belong to the next slab: faces refer to
// them as -1 - r, r being the vertex's rank in that plane's scan order (and so its local id in the
// next slab, which creates its first plane's vertices first).
struct SlabOutput {
    std::vector<Vec3> points;            // world, mm
    std::vector<Eigen::Vector3i> faces;  // local vertex ids, or -1 - r for the next slab's r-th vertex
    std::size_t bottomCount = 0;         // vertices of the first plane (local ids 0 .. bottomCount-1)
    std::size_t topCount = 0;            // vertices of the last plane (not in points)
};

constexpr std::uint64_t kAllInside = 0x0101010101010101ull;

std::uint64_t load8(const unsigned char* p) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    return w;
}

// True when eight inside flags starting at a are all 0 or all 1.
bool uniform8(std::uint64_t a) {
    return a == 0 || a == kAllInside;
}

// The grid the extractor walks: the volume itself, or a virtual one (closeBorders: padded by one layer
// of far-below voxels; mask: values pushed to its side of the level) produced a plane at a time.
struct Grid {
    const Volume* volume = nullptr;
    const VoxelMask* mask = nullptr;
    bool pad = false;
    float up = 0, down = 0;  // mask: inside at least `up`, outside at most `down`
    float below = 0;         // the padding value
    int nx = 0, ny = 0, nz = 0;
    Vec3 origin;             // world point of walked index (0, 0, 0)

    Grid(const Volume& v, const IsosurfaceOptions& o)
        : volume(&v), mask(o.mask), pad(o.closeBorders), nx(v.nx() + 2 * pad), ny(v.ny() + 2 * pad),
          nz(v.nz() + 2 * pad), origin(v.indexToWorld(Vec3::Constant(pad ? -1.0 : 0.0))) {
        const float iso = static_cast<float>(o.isoValue);
        up = iso + o.maskMargin;
        down = iso - o.maskMargin;
        below = static_cast<float>(std::min(o.isoValue, 0.0) - 1e30);
    }

    // Plane k of the walked grid: straight from the volume, or written into `buffer`.
    const float* plane(int k, std::vector<float>& buffer) const {
        const std::size_t n = static_cast<std::size_t>(nx) * ny;
        if (!pad && !mask) return volume->voxels().data() + static_cast<std::size_t>(k) * n;
        buffer.resize(n);
        const int kv = k - pad;
        if (kv < 0 || kv >= volume->nz()) {
            std::fill(buffer.begin(), buffer.end(), below);
            return buffer.data();
        }
        const int vx = volume->nx();
        for (int j = 0; j < ny; ++j) {
            float* row = buffer.data() + static_cast<std::size_t>(j) * nx;
            const int jv = j - pad;
            if (jv < 0 || jv >= volume->ny()) {
                std::fill_n(row, nx, below);
                continue;
            }
            if (pad) row[0] = row[nx - 1] = below;
            float* out = row + pad;
            const std::size_t q = volume->index(0, jv, kv);
            const float* f = volume->voxels().data() + q;
            if (!mask) {
                std::copy_n(f, vx, out);
                continue;
            }
            const std::uint8_t* m = mask->inside.data() + q;
            for (int i = 0; i < vx; ++i) out[i] = m[i] ? std::max(f[i], up) : std::min(f[i], down);
        }
        return buffer.data();
    }
};

class SlabExtractor {
  public:
    SlabExtractor(const Grid& g, const Volume& v, float iso)
        : g_(g), iso_(iso), nx_(g.nx), ny_(g.ny), toWorld_(v.direction() * v.spacing().asDiagonal()) {
        const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
        planeIds_[0].reset(new int[n * 3]);
        planeIds_[1].reset(new int[n * 3]);
        crossIds_.reset(new int[n * 4]);
        inside_[0].reset(new unsigned char[n]);
        inside_[1].reset(new unsigned char[n]);
    }

    // Cube layers z0 .. z1-1; `last` when plane z1 is not shared with a following slab.
    SlabOutput run(int z0, int z1, bool last) {
        SlabOutput out;
        out_ = &out;
        planes_[0] = g_.plane(z0, buffers_[0]);
        classify(0);
        buildPlane(z0, 0, false);
        out.bottomCount = out.points.size();
        for (int k = z0; k < z1; ++k) {
            planes_[1] = g_.plane(k + 1, buffers_[1]);
            classify(1);
            buildPlane(k + 1, 1, k + 1 == z1 && !last);
            buildCross(k);
            triangulateLayer(k);
            std::swap(planeIds_[0], planeIds_[1]);
            std::swap(inside_[0], inside_[1]);
            std::swap(planes_[0], planes_[1]);
            std::swap(buffers_[0], buffers_[1]);
        }
        return out;
    }

  private:
    void classify(int slot) {
        const float* f = planes_[slot];
        unsigned char* in = inside_[slot].get();
        const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
        for (std::size_t q = 0; q < n; ++q) in[q] = f[q] >= iso_;
    }

    int addVertex(int i, int j, int k, int dx, int dy, int dz, float fa, float fb) {
        double t = (static_cast<double>(iso_) - fa) / (static_cast<double>(fb) - fa);
        if (!(t >= 0.0 && t <= 1.0)) t = 0.5;  // a NaN endpoint
        if (deferred_) return -1 - static_cast<int>(out_->topCount++);
        out_->points.push_back(g_.origin + toWorld_ * Vec3(i + t * dx, j + t * dy, k + t * dz));
        return static_cast<int>(out_->points.size() - 1);
    }

    // Vertices on the crossed x, y and xy edges of plane k; `deferred` numbers them for the next slab.
    void buildPlane(int k, int slot, bool deferred) {
        deferred_ = deferred;
        const float* f = planes_[slot];
        const unsigned char* in = inside_[slot].get();
        int* ids = planeIds_[slot].get();
        for (int j = 0; j < ny_; ++j) {
            const bool hasNextRow = j + 1 < ny_;
            for (int i = 0; i < nx_; ++i) {
                const std::size_t q = static_cast<std::size_t>(j) * nx_ + i;
                if (i + 8 < nx_) {  // skip eight voxels whose edges all stay on one side
                    const std::uint64_t a = load8(in + q);
                    if (uniform8(a) && load8(in + q + 1) == a &&
                        (!hasNextRow || (load8(in + q + nx_) == a && load8(in + q + nx_ + 1) == a))) {
                        i += 7;
                        continue;
                    }
                }
                const bool a = in[q];
                auto edge = [&](int code, std::size_t r, int dx, int dy) {
                    if (a == static_cast<bool>(in[r])) return;
                    ids[q * 3 + code] = addVertex(i, j, k, dx, dy, 0, f[q], f[r]);
                };
                if (i + 1 < nx_) edge(0, q + 1, 1, 0);
                if (hasNextRow) edge(1, q + nx_, 0, 1);
                if (i + 1 < nx_ && hasNextRow) edge(2, q + nx_ + 1, 1, 1);
            }
        }
        deferred_ = false;
    }

    void buildCross(int k) {
        const float* f0 = planes_[0];
        const float* f1 = planes_[1];
        const unsigned char* in0 = inside_[0].get();
        const unsigned char* in1 = inside_[1].get();
        int* ids = crossIds_.get();
        for (int j = 0; j < ny_; ++j)
            for (int i = 0; i < nx_; ++i) {
                const std::size_t q = static_cast<std::size_t>(j) * nx_ + i;
                if (i + 8 < nx_ && j + 1 < ny_) {
                    const std::uint64_t a = load8(in0 + q);
                    if (uniform8(a) && load8(in1 + q) == a && load8(in1 + q + 1) == a && load8(in1 + q + nx_) == a &&
                        load8(in1 + q + nx_ + 1) == a) {
                        i += 7;
                        continue;
                    }
                }
                const bool a = in0[q];
                auto edge = [&](int code, std::size_t r, int dx, int dy) {
                    if (a == static_cast<bool>(in1[r])) return;
                    ids[q * 4 + code] = addVertex(i, j, k, dx, dy, 1, f0[q], f1[r]);
                };
                edge(0, q, 0, 0);
                if (i + 1 < nx_) edge(1, q + 1, 1, 0);
                if (j + 1 < ny_) edge(2, q + nx_, 0, 1);
                if (i + 1 < nx_ && j + 1 < ny_) edge(3, q + nx_ + 1, 1, 1);
            }
    }

    // Vertex id of the crossed edge between cube corners ca and cb of cube (i, j, layer).
    int edgeVertex(std::size_t q, int ca, int cb) const {
        const int lower = (ca & cb) == ca ? ca : cb;
        const int dir = ca ^ cb;
        const std::size_t g =
            q + static_cast<std::size_t>(lower & 1) + static_cast<std::size_t>((lower >> 1) & 1) * nx_;
        if (dir & 4) return crossIds_[g * 4 + kCrossCode[dir]];
        return planeIds_[(lower >> 2) & 1][g * 3 + kPlaneCode[dir]];
    }

    void triangulateLayer(int) {
        const TetTables& tt = tables();
        const unsigned char* in0 = inside_[0].get();
        const unsigned char* in1 = inside_[1].get();
        for (int j = 0; j + 1 < ny_; ++j) {
            const std::size_t row = static_cast<std::size_t>(j) * nx_;
            for (int i = 0; i + 1 < nx_; ++i) {
                const std::size_t q = row + i;
                if (i + 8 < nx_) {  // skip eight cubes with all corners on one side
                    const std::uint64_t a = load8(in0 + q);
                    if (uniform8(a) && load8(in0 + q + 1) == a && load8(in0 + q + nx_) == a &&
                        load8(in0 + q + nx_ + 1) == a && load8(in1 + q) == a && load8(in1 + q + 1) == a &&
                        load8(in1 + q + nx_) == a && load8(in1 + q + nx_ + 1) == a) {
                        i += 7;
                        continue;
                    }
                }
                const int mask = in0[q] | in0[q + 1] << 1 | in0[q + nx_] << 2 | in0[q + nx_ + 1] << 3 | in1[q] << 4 |
                                 in1[q + 1] << 5 | in1[q + nx_] << 6 | in1[q + nx_ + 1] << 7;
                if (mask == 0 || mask == 255) continue;
                for (const auto& tet : tt.tets) {
                    const int tm = ((mask >> tet[0]) & 1) | ((mask >> tet[1]) & 1) << 1 | ((mask >> tet[2]) & 1) << 2 |
                                   ((mask >> tet[3]) & 1) << 3;
                    const TetTables::Case& c = tt.cases[tm];
                    for (int t = 0; t < c.triangleCount; ++t) {
                        Eigen::Vector3i face;
                        for (int s = 0; s < 3; ++s)
                            face[s] = edgeVertex(q, tet[c.triangles[t][s][0]], tet[c.triangles[t][s][1]]);
                        out_->faces.push_back(face);
                    }
                }
            }
        }
    }

    const Grid& g_;
    const float* planes_[2] = {nullptr, nullptr};  // values of the layer's bottom and top planes
    std::vector<float> buffers_[2];                 // their storage when the grid is virtual
    float iso_;
    int nx_, ny_;
    Mat3 toWorld_;
    SlabOutput* out_ = nullptr;
    bool deferred_ = false;
    std::unique_ptr<int[]> planeIds_[2];  // (plane point, x|y|xy) -> vertex id; slot 0 = layer bottom
    std::unique_ptr<int[]> crossIds_;     // (bottom point, z|xz|yz|xyz) -> vertex id
    std::unique_ptr<unsigned char[]> inside_[2];
};

}  // namespace

mesh::TriangleMesh extractIsosurface(const Volume& input, const IsosurfaceOptions& options) {
    mesh::TriangleMesh mesh;
    if (input.empty()) return mesh;
    assert(!options.mask || options.mask->dims == input.dims());
    const Grid grid(input, options);
    if (grid.nz < 2 || grid.ny < 2 || grid.nx < 2) return mesh;
    const float iso = static_cast<float>(options.isoValue);

    const int layers = grid.nz - 1;
    const int slabCount = std::clamp(layers / 8, 1, 64);
    std::vector<SlabOutput> slabs(slabCount);
    tbb::parallel_for(0, slabCount, [&](int s) {
        const int z0 = static_cast<int>(static_cast<long long>(layers) * s / slabCount);
        const int z1 = static_cast<int>(static_cast<long long>(layers) * (s + 1) / slabCount);
        SlabExtractor extractor(grid, input, iso);
        slabs[s] = extractor.run(z0, z1, s + 1 == slabCount);
    });

    // Concatenate; a slab's deferred ids -1 - r are the next slab's local ids r.
    std::vector<std::size_t> vertexBase(slabCount + 1, 0), faceBase(slabCount + 1, 0);
    for (int s = 0; s < slabCount; ++s) {
        assert(s + 1 == slabCount || slabs[s].topCount == slabs[s + 1].bottomCount);
        vertexBase[s + 1] = vertexBase[s] + slabs[s].points.size();
        faceBase[s + 1] = faceBase[s] + slabs[s].faces.size();
    }
    resizeWithHugePages(mesh.positions, vertexBase[slabCount]);
    resizeWithHugePages(mesh.faces, faceBase[slabCount]);
    const bool flip = input.direction().determinant() < 0.0;  // a mirrored frame reverses the winding
    tbb::parallel_for(0, slabCount, [&](int s) {
        SlabOutput& slab = slabs[s];
        std::copy(slab.points.begin(), slab.points.end(), mesh.positions.begin() + vertexBase[s]);
        const auto base = static_cast<int>(vertexBase[s]);
        const auto nextBase = static_cast<int>(vertexBase[s + 1]);
        for (std::size_t f = 0; f < slab.faces.size(); ++f) {
            Eigen::Vector3i face;
            for (int c = 0; c < 3; ++c) {
                const int id = slab.faces[f][c];
                face[c] = id >= 0 ? base + id : nextBase - 1 - id;
            }
            if (flip) std::swap(face[1], face[2]);
            mesh.faces[faceBase[s] + f] = face;
        }
        slab = SlabOutput();
    });
    if (options.normals) mesh.computeVertexNormals();
    return mesh;
}

}  // namespace likeness::volume

// Tensor-product evaluation (seed 002, equations 5 and 9) and exact refinement of uniform cubic
// B-splines by subdivision (Lane–Riesenfeld masks), the basis of the hierarchical surface.
#include "spline/tensor_surface.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"
#include "spline/cubic_basis.h"

namespace likeness::spline {

namespace {

// du x dv normalised; false where it vanishes (at the crown pole), whose normal needs duv.
// Written on scalars: the partials were just stored component by component, and reading them back
// as 16-byte pairs (what Eigen's cross product compiles to) stalls on store forwarding, which made
// this the hottest line of a tessellation.
inline bool crossNormal(const Vec3& du, const Vec3& dv, Vec3& n) {
    const double ax = du.x(), ay = du.y(), az = du.z();
    const double bx = dv.x(), by = dv.y(), bz = dv.z();
    const double nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
    const double n2 = nx * nx + ny * ny + nz * nz;
    const double s2 = ax * ax + ay * ay + az * az + bx * bx + by * by + bz * bz;
    if (!(n2 > 1e-24 * s2 * s2)) return false;
    const double inv = 1.0 / std::sqrt(n2);
    n = Vec3(nx * inv, ny * inv, nz * inv);
    return true;
}

}  // namespace

Vec3 surfaceNormal(const Vec3& du, const Vec3& dv, const Vec3& duv) {
    Vec3 n;
    if (crossNormal(du, dv, n)) return n;
    // At the crown du = 0; for v = 1 - e, du ~ -e duv, so du x dv ~ e (dv x duv).
    n = dv.cross(duv);
    const double len = n.norm();
    return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

TensorSurface::TensorSurface(const SurfaceDomain& domain)
    : TensorSurface(domain, std::vector<Vec3>(domain.size(), Vec3::Zero())) {}

TensorSurface::TensorSurface(const SurfaceDomain& domain, std::vector<Vec3> controlPoints)
    : domain_(domain), points_(std::move(controlPoints)) {
    domain_.validate();
    if (points_.size() != domain_.size())
        throw Error("tensor surface: " + std::to_string(points_.size()) + " control points for a grid of " +
                    std::to_string(domain_.size()));
}

SurfacePoint TensorSurface::evaluate(const Stencil& st, bool withNormal) const {
    SurfacePoint sp;
    Vec3 duv = Vec3::Zero();
    for (int k = 0; k < st.count; ++k) {
        const Vec3& p = points_[st.index[k]];
        sp.position += st.w[k] * p;
        sp.du += st.wu[k] * p;
        sp.dv += st.wv[k] * p;
        if (withNormal) duv += st.wuv[k] * p;
    }
    if (withNormal) sp.normal = surfaceNormal(sp.du, sp.dv, duv);
    return sp;
}

SurfacePoint TensorSurface::evaluate(double u, double v) const {
    return evaluate(makeStencil(domain_, u, v));
}

Vec3 TensorSurface::evaluatePosition(const Stencil& st) const {
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < st.count; ++k) p += st.w[k] * points_[st.index[k]];
    return p;
}

Vec3 TensorSurface::evaluatePosition(double u, double v) const {
    // As evaluatePosition(makeStencil(...)), term for term, without building the stencil.
    const StencilCell cell = stencilCell(domain_, u, v);
    const std::array<double, 4> bu = cubicValues(cell.su), bv = cubicValues(cell.sv);
    Vec3 p = Vec3::Zero();
    forStencilPoints(domain_, cell, [&](int, int index, int a, int b) { p += (bu[a] * bv[b]) * points_[index]; });
    return p;
}

namespace {

// The cubic weights of one grid line at knot-unit parameter t (value and derivative per parameter
// unit), without the taps that vanish (a sample on a knot reads three control lines, not four).
struct GridTaps {
    int first = 0;  // cell - 1 + the first tap kept
    int count = 0;
    std::array<double, 4> w{}, d{};
};

GridTaps gridTaps(double t, int cells, bool periodic) {
    int cell;
    double s;
    if (periodic) {
        const double f = std::floor(t);
        cell = static_cast<int>(f);
        s = t - f;
    } else {
        cell = std::clamp(static_cast<int>(std::floor(t)), 0, cells - 1);
        s = t - cell;
    }
    const CubicWeights b = cubicWeights(s);
    int lo = 0, hi = 4;
    while (lo < hi && b.value[lo] == 0.0 && b.d1[lo] == 0.0) ++lo;
    while (hi > lo && b.value[hi - 1] == 0.0 && b.d1[hi - 1] == 0.0) --hi;
    GridTaps g;
    g.first = cell - 1 + lo;
    g.count = hi - lo;
    for (int k = 0; k < g.count; ++k) {
        g.w[k] = b.value[lo + k];
        g.d[k] = b.d1[lo + k] * cells;
    }
    return g;
}

// Separable grid evaluation; sink(index, position, du, dv, normal) receives each point (normal zero
// unless kNormals).
template <bool kNormals, typename Sink>
void evaluateGridInto(const SurfaceDomain& domain_, const std::vector<Vec3>& points_, const std::vector<double>& us,
                      const std::vector<double>& vs, Sink sink) {
    const int cols = domain_.columns();
    // Per u sample: its stored columns and weights (row-independent).
    struct ColumnTaps {
        GridTaps taps;
        std::array<int, 4> col;
    };
    thread_local std::vector<ColumnTaps> cw;
    cw.resize(us.size());
    for (std::size_t a = 0; a < us.size(); ++a) {
        cw[a].taps = gridTaps(us[a] * domain_.cellsU, domain_.cellsU, domain_.periodicU);
        for (int k = 0; k < cw[a].taps.count; ++k) {
            const int i = cw[a].taps.first + k;
            cw[a].col[k] = domain_.periodicU ? wrapIndex(i, cols) : i + 1;
        }
    }
    // Per v sample: the rows combined in v for every stored column (q: value, qv: v derivative).
    thread_local std::vector<Vec3> qBuffer, qvBuffer;
    qBuffer.resize(cols);
    qvBuffer.resize(cols);
    Vec3* const q = qBuffer.data();
    Vec3* const qv = qvBuffer.data();
    const ColumnTaps* const taps = cw.data();
    const int halfShift = domain_.cellsU / 2;
    for (std::size_t b = 0; b < vs.size(); ++b) {
        const GridTaps bv = gridTaps(vs[b] * domain_.cellsV, domain_.cellsV, false);
        for (int c = 0; c < cols; ++c) {
            q[c].setZero();
            qv[c].setZero();
        }
        for (int r = 0; r < bv.count; ++r) {
            int j = bv.first + r;
            const bool mirrored = domain_.closedCrown && j == domain_.cellsV + 1;
            if (mirrored) j = domain_.cellsV - 1;
            const Vec3* row = &points_[static_cast<std::size_t>(j + 1) * cols];
            const double w = bv.w[r], d = bv.d[r];
            auto add = [&](int c, const Vec3& p) {
                q[c] += w * p;
                qv[c] += d * p;
            };
            if (mirrored)
                for (int c = 0; c < cols; ++c) add(c, row[(c + halfShift) % cols]);
            else
                for (int c = 0; c < cols; ++c) add(c, row[c]);
        }
        const std::size_t base = b * us.size();
        for (std::size_t a = 0; a < us.size(); ++a) {
            const GridTaps& t = taps[a].taps;
            const int* col = taps[a].col.data();
            Vec3 position = Vec3::Zero(), du = Vec3::Zero(), dv = Vec3::Zero(), n = Vec3::Zero();
            for (int k = 0; k < t.count; ++k) {
                const Vec3& p = q[col[k]];
                position += t.w[k] * p;
                du += t.d[k] * p;
                dv += t.w[k] * qv[col[k]];
            }
            if (kNormals && !crossNormal(du, dv, n)) {
                Vec3 duv = Vec3::Zero();
                for (int k = 0; k < t.count; ++k) duv += t.d[k] * qv[col[k]];
                n = surfaceNormal(du, dv, duv);
            }
            sink(base + a, position, du, dv, n);
        }
    }
}

}  // namespace

void TensorSurface::evaluateGrid(const std::vector<double>& us, const std::vector<double>& vs,
                                 std::vector<SurfacePoint>& out) const {
    out.resize(us.size() * vs.size());
    evaluateGridInto<true>(domain_, points_, us, vs,
                           [&](std::size_t k, const Vec3& p, const Vec3& du, const Vec3& dv, const Vec3& n) {
                               out[k] = SurfacePoint{p, du, dv, n};
                           });
}

void TensorSurface::evaluateGrid(const std::vector<double>& us, const std::vector<double>& vs, Vec3* positions,
                                 Vec3* normals) const {
    if (!normals) {
        evaluateGridInto<false>(
            domain_, points_, us, vs,
            [&](std::size_t k, const Vec3& p, const Vec3&, const Vec3&, const Vec3&) { positions[k] = p; });
        return;
    }
    evaluateGridInto<true>(domain_, points_, us, vs,
                           [&](std::size_t k, const Vec3& p, const Vec3&, const Vec3&, const Vec3& n) {
                               positions[k] = p;
                               normals[k] = n;
                           });
}

namespace {

// The cubic subdivision masks (1,6,1)/8 at even and (1,1)/2 at odd refined indices. The whole-net and
// single-point routes below both use these, so that they give the same bits.
inline Vec3 evenMask(const Vec3& a, const Vec3& b, const Vec3& c) {
    return (a + 6.0 * b + c) / 8.0;
}
inline Vec3 oddMask(const Vec3& a, const Vec3& b) {
    return (a + b) / 2.0;
}

// Refined logical index k of one curve; get(i) reads logical coarse index i.
template <typename Get>
Vec3 refinedAt(int k, Get get) {
    const int i = k >> 1;  // floor(k/2)
    return (k & 1) ? oddMask(get(i), get(i + 1)) : evenMask(get(i - 1), get(i), get(i + 1));
}

}  // namespace

TensorSurface TensorSurface::subdivided() const {
    TensorSurface out;
    subdivideInto(out);
    return out;
}

void TensorSurface::subdivideInto(TensorSurface& out) const {
    const SurfaceDomain& d = domain_;
    const SurfaceDomain f = d.refined();
    const int cols = d.columns();
    const int fcols = f.columns();
    // Pass 1: refine every stored row in u into a scratch grid (rows x fcols), plus the mirrored row
    // of a closed crown (row cellsV-1 seen across the pole, shifted by half the refined columns).
    thread_local std::vector<Vec3> rowsU;
    rowsU.resize(static_cast<std::size_t>(d.rows() + 1) * fcols);
    for (int r = 0; r < d.rows(); ++r) {
        const Vec3* row = &points_[static_cast<std::size_t>(r) * cols];
        Vec3* dst = &rowsU[static_cast<std::size_t>(r) * fcols];
        if (d.periodicU) {
            auto get = [&](int i) -> const Vec3& { return row[wrapIndex(i, cols)]; };
            for (int k = 0; k < fcols; ++k) dst[k] = refinedAt(k, get);
        } else {
            auto get = [&](int i) -> const Vec3& { return row[i + 1]; };
            for (int k = -1; k <= 2 * d.cellsU + 1; ++k) dst[k + 1] = refinedAt(k, get);
        }
    }
    Vec3* mirror = &rowsU[static_cast<std::size_t>(d.rows()) * fcols];
    if (d.closedCrown) {
        const Vec3* source = &rowsU[static_cast<std::size_t>(d.cellsV) * fcols];
        for (int c = 0; c < fcols; ++c) mirror[c] = source[(c + fcols / 2) % fcols];
    }
    auto rowU = [&](int j) -> const Vec3* {
        if (d.closedCrown && j == d.cellsV + 1) return mirror;
        return &rowsU[static_cast<std::size_t>(j + 1) * fcols];
    };
    // Pass 2: refine in v, a whole refined row at a time (rows of a crown up to 2 cellsV only).
    out.domain_ = f;
    out.points_.resize(f.size());
    for (int k = -1; k + 1 < f.rows(); ++k) {
        Vec3* dst = &out.points_[static_cast<std::size_t>(k + 1) * fcols];
        const int j = k >> 1;
        if (k & 1) {
            const Vec3 *a = rowU(j), *b = rowU(j + 1);
            for (int c = 0; c < fcols; ++c) dst[c] = oddMask(a[c], b[c]);
        } else {
            const Vec3 *a = rowU(j - 1), *b = rowU(j), *c2 = rowU(j + 1);
            for (int c = 0; c < fcols; ++c) dst[c] = evenMask(a[c], b[c], c2[c]);
        }
    }
}

Vec3 TensorSurface::subdividedControlPoint(int i, int j) const {
    const SurfaceDomain& d = domain_;
    const int cols = d.columns();
    // Refined column i reads logical columns m-1, m, m+1 (m = floor(i/2)); across a closed crown the
    // mirrored row reads them half a turn away.
    const int m = i >> 1, n = j >> 1;
    int col[3], mirrored[3];
    for (int t = 0; t < 3; ++t) col[t] = d.periodicU ? wrapIndex(m - 1 + t, cols) : m + t;
    const bool mirror = d.closedCrown && n == d.cellsV;  // reads row cellsV + 1
    if (mirror)
        for (int t = 0; t < 3; ++t) mirrored[t] = wrapIndex(m - 1 + t + d.cellsU / 2, cols);
    auto rowU = [&](int r) -> Vec3 {
        const int* c = col;
        if (mirror && r == d.cellsV + 1) {
            r = d.cellsV - 1;
            c = mirrored;
        }
        const Vec3* row = &points_[static_cast<std::size_t>(r + 1) * cols];
        return (i & 1) ? oddMask(row[c[1]], row[c[2]]) : evenMask(row[c[0]], row[c[1]], row[c[2]]);
    };
    return (j & 1) ? oddMask(rowU(n), rowU(n + 1)) : evenMask(rowU(n - 1), rowU(n), rowU(n + 1));
}

}  // namespace likeness::spline

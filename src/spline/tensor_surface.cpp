// Tensor-product evaluation (seed 002, equations 5 and 9) and exact refinement of uniform cubic
// B-splines by subdivision (Lane–Riesenfeld masks), the basis of the hierarchical surface.
#include "spline/tensor_surface.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"
#include "spline/cubic_basis.h"

namespace likeness::spline {

Vec3 surfaceNormal(const Vec3& du, const Vec3& dv, const Vec3& duv) {
    Vec3 n = du.cross(dv);
    const double n2 = n.squaredNorm();
    const double s2 = du.squaredNorm() + dv.squaredNorm();
    if (n2 > 1e-24 * s2 * s2) return n / std::sqrt(n2);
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

Vec3 TensorSurface::evaluatePosition(double u, double v) const {
    const Stencil st = makeStencil(domain_, u, v);
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < st.count; ++k) p += st.w[k] * points_[st.index[k]];
    return p;
}

namespace {

// Separable grid evaluation; sink(index, position, du, dv, normal) receives each point.
template <typename Sink>
void evaluateGridInto(const SurfaceDomain& domain_, const std::vector<Vec3>& points_, const std::vector<double>& us,
                      const std::vector<double>& vs, Sink sink) {
    const int cols = domain_.columns();
    // Per u sample: four stored columns and their weights (row-independent).
    struct ColumnWeights {
        std::array<int, 4> col;
        std::array<double, 4> w, d;
    };
    std::vector<ColumnWeights> cw(us.size());
    for (std::size_t a = 0; a < us.size(); ++a) {
        const double t = us[a] * domain_.cellsU;
        int cell;
        double s;
        if (domain_.periodicU) {
            const double f = std::floor(t);
            cell = static_cast<int>(f);
            s = t - f;
        } else {
            cell = std::clamp(static_cast<int>(std::floor(t)), 0, domain_.cellsU - 1);
            s = t - cell;
        }
        const CubicWeights bu = cubicWeights(s);
        for (int k = 0; k < 4; ++k) {
            cw[a].col[k] = domain_.periodicU ? (((cell - 1 + k) % cols) + cols) % cols : cell + k;
            cw[a].w[k] = bu.value[k];
            cw[a].d[k] = bu.d1[k] * domain_.cellsU;
        }
    }
    thread_local std::vector<Vec3> q, qv;
    q.resize(cols);
    qv.resize(cols);
    const int halfShift = domain_.cellsU / 2;
    for (std::size_t b = 0; b < vs.size(); ++b) {
        const double t = vs[b] * domain_.cellsV;
        const int cell = std::clamp(static_cast<int>(std::floor(t)), 0, domain_.cellsV - 1);
        const CubicWeights bv = cubicWeights(t - cell);
        for (int c = 0; c < cols; ++c) {
            q[c].setZero();
            qv[c].setZero();
        }
        for (int r = 0; r < 4; ++r) {
            int j = cell - 1 + r;
            int shift = 0;
            if (domain_.closedCrown && j == domain_.cellsV + 1) {
                j = domain_.cellsV - 1;
                shift = halfShift;
            }
            const Vec3* row = &points_[static_cast<std::size_t>(j + 1) * cols];
            const double w = bv.value[r], d = bv.d1[r] * domain_.cellsV;
            for (int c = 0; c < cols; ++c) {
                const Vec3& p = row[shift ? (c + shift) % cols : c];
                q[c] += w * p;
                qv[c] += d * p;
            }
        }
        for (std::size_t a = 0; a < us.size(); ++a) {
            Vec3 position = Vec3::Zero(), du = Vec3::Zero(), dv = Vec3::Zero(), duv = Vec3::Zero();
            for (int k = 0; k < 4; ++k) {
                const int c = cw[a].col[k];
                position += cw[a].w[k] * q[c];
                du += cw[a].d[k] * q[c];
                dv += cw[a].w[k] * qv[c];
                duv += cw[a].d[k] * qv[c];
            }
            sink(b * us.size() + a, position, du, dv, surfaceNormal(du, dv, duv));
        }
    }
}

}  // namespace

void TensorSurface::evaluateGrid(const std::vector<double>& us, const std::vector<double>& vs,
                                 std::vector<SurfacePoint>& out) const {
    out.resize(us.size() * vs.size());
    evaluateGridInto(domain_, points_, us, vs,
                     [&](std::size_t k, const Vec3& p, const Vec3& du, const Vec3& dv, const Vec3& n) {
                         out[k] = SurfacePoint{p, du, dv, n};
                     });
}

void TensorSurface::evaluateGrid(const std::vector<double>& us, const std::vector<double>& vs, Vec3* positions,
                                 Vec3* normals) const {
    evaluateGridInto(domain_, points_, us, vs,
                     [&](std::size_t k, const Vec3& p, const Vec3&, const Vec3&, const Vec3& n) {
                         positions[k] = p;
                         if (normals) normals[k] = n;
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

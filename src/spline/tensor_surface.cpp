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
    const double scale = du.norm() + dv.norm();
    if (n.norm() > 1e-12 * scale * scale) return n.normalized();
    // At the crown du = 0; for v = 1 - e, du ~ -e duv, so du x dv ~ e (dv x duv).
    n = dv.cross(duv);
    const double len = n.norm();
    return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

TensorSurface::TensorSurface(const SurfaceDomain& domain) : TensorSurface(domain, std::vector<Vec3>(domain.size(), Vec3::Zero())) {}

TensorSurface::TensorSurface(const SurfaceDomain& domain, std::vector<Vec3> controlPoints)
    : domain_(domain), points_(std::move(controlPoints)) {
    domain_.validate();
    if (points_.size() != domain_.size())
        throw Error("tensor surface: " + std::to_string(points_.size()) + " control points for a grid of " +
                    std::to_string(domain_.size()));
}

SurfacePoint TensorSurface::evaluate(const Stencil& st) const {
    SurfacePoint sp;
    Vec3 duv = Vec3::Zero();
    for (int k = 0; k < st.count; ++k) {
        const Vec3& p = points_[st.index[k]];
        sp.position += st.w[k] * p;
        sp.du += st.wu[k] * p;
        sp.dv += st.wv[k] * p;
        duv += st.wuv[k] * p;
    }
    sp.normal = surfaceNormal(sp.du, sp.dv, duv);
    return sp;
}

SurfacePoint TensorSurface::evaluate(double u, double v) const { return evaluate(makeStencil(domain_, u, v)); }

Vec3 TensorSurface::evaluatePosition(double u, double v) const {
    const Stencil st = makeStencil(domain_, u, v);
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < st.count; ++k) p += st.w[k] * points_[st.index[k]];
    return p;
}

void TensorSurface::evaluateGrid(const std::vector<double>& us, const std::vector<double>& vs,
                                 std::vector<SurfacePoint>& out) const {
    const int cols = domain_.columns();
    out.resize(us.size() * vs.size());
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
    std::vector<Vec3> q(cols), qv(cols);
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
            SurfacePoint& sp = out[b * us.size() + a];
            sp.position.setZero();
            sp.du.setZero();
            sp.dv.setZero();
            Vec3 duv = Vec3::Zero();
            for (int k = 0; k < 4; ++k) {
                const int c = cw[a].col[k];
                sp.position += cw[a].w[k] * q[c];
                sp.du += cw[a].d[k] * q[c];
                sp.dv += cw[a].w[k] * qv[c];
                duv += cw[a].d[k] * qv[c];
            }
            sp.normal = surfaceNormal(sp.du, sp.dv, duv);
        }
    }
}

namespace {

// One curve of control points refined: input n+3 (open) or n (periodic) points, output 2n+3 or 2n.
// Logical index k of the output: even 2i -> (P[i-1] + 6 P[i] + P[i+1]) / 8; odd 2i+1 -> (P[i] + P[i+1]) / 2.
template <typename Get>
void refineCurve(int cells, bool periodic, Get get, std::vector<Vec3>& out) {
    if (periodic) {
        out.resize(2 * cells);
        for (int i = 0; i < cells; ++i) {
            out[2 * i] = (get(i - 1) + 6.0 * get(i) + get(i + 1)) / 8.0;
            out[2 * i + 1] = (get(i) + get(i + 1)) / 2.0;
        }
        return;
    }
    // Open: logical -1..cells+1 -> logical -1..2cells+1 (stored at k+1).
    out.resize(2 * cells + 3);
    for (int k = -1; k <= 2 * cells + 1; ++k) {
        const int i = k >> 1;  // floor(k/2)
        out[k + 1] = (k & 1) ? Vec3((get(i) + get(i + 1)) / 2.0) : Vec3((get(i - 1) + 6.0 * get(i) + get(i + 1)) / 8.0);
    }
}

}  // namespace

TensorSurface TensorSurface::subdivided() const {
    const SurfaceDomain& d = domain_;
    const SurfaceDomain f = d.refined();
    const int cols = d.columns();
    // Pass 1: refine every stored row in u (the mirrored row is refined from its source later).
    std::vector<std::vector<Vec3>> rowsU(d.rows());
    for (int r = 0; r < d.rows(); ++r) {
        const Vec3* row = &points_[static_cast<std::size_t>(r) * cols];
        auto get = [&](int i) -> const Vec3& { return d.periodicU ? row[((i % cols) + cols) % cols] : row[i + 1]; };
        refineCurve(d.cellsU, d.periodicU, get, rowsU[r]);
    }
    const int fcols = f.columns();
    // Row accessor on the u-refined grid by logical row j, honouring the crown mirror (shift by
    // half the refined columns).
    auto rowAt = [&](int j, int c) -> const Vec3& {
        if (d.closedCrown && j == d.cellsV + 1) return rowsU[d.cellsV][(c + fcols / 2) % fcols];
        return rowsU[j + 1][c];
    };
    TensorSurface out(f);
    std::vector<Vec3> column;
    for (int c = 0; c < fcols; ++c) {
        auto get = [&](int j) -> const Vec3& { return rowAt(j, c); };
        refineCurve(d.cellsV, false, get, column);
        // column holds logical rows -1..2cellsV+1; the crown stores rows up to 2cellsV only.
        for (int r = 0; r < f.rows(); ++r) out.points_[static_cast<std::size_t>(r) * fcols + c] = column[r];
    }
    return out;
}

}  // namespace likeness::spline

// Foot point of a point on a bicubic surface: nearest sample of a coarse grid, then damped Newton on
// f(u,v) = |S(u,v) - p|^2 / 2 with gradient g = (S_u . r, S_v . r), r = S - p, and Hessian
// H = [S_u.S_u + S_uu.r, S_u.S_v + S_uv.r; ., S_v.S_v + S_vv.r], the second partials exact from the
// second derivatives of the cubic basis.
#include "spline/closest_parameter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "spline/cubic_basis.h"

namespace likeness::spline {
namespace {

struct Local {
    Vec3 r;              // S - p
    Vec3 du, dv;         // first partials
    Vec3 duu, duv, dvv;  // second partials
    double f;            // |r|^2 / 2
};

// The knot cell and local coordinate of knot parameter t, exactly as makeStencil locates them.
void locateCell(double t, int cells, bool periodic, int& cell, double& s) {
    if (periodic) {
        const double f = std::floor(t);
        cell = static_cast<int>(f);
        s = t - f;
        if (s >= 1.0) {
            s -= 1.0;
            ++cell;
        }
        cell = ((cell % cells) + cells) % cells;
        return;
    }
    cell = std::clamp(static_cast<int>(std::floor(t)), 0, cells - 1);
    s = t - cell;
}

// Position and first and second partials at (u,v) in one pass over the 16 control points: the
// control point indices of makeStencil (k = 4 b + a) with the cubic weights and their derivatives.
Local local(const TensorSurface& surface, const Vec3& p, const Vec2& uv) {
    const SurfaceDomain& d = surface.domain();
    const Stencil st = makeStencil(d, uv.x(), uv.y());
    int cu, cv;
    double su, sv;
    locateCell(uv.x() * d.cellsU, d.cellsU, d.periodicU, cu, su);
    locateCell(uv.y() * d.cellsV, d.cellsV, false, cv, sv);
    const CubicWeights bu = cubicWeights(su), bv = cubicWeights(sv);
    const double nu = d.cellsU, nv = d.cellsV;
    const std::vector<Vec3>& P = surface.controlPoints();
    Local l;
    Vec3 pos = Vec3::Zero();
    l.du = l.dv = l.duu = l.duv = l.dvv = Vec3::Zero();
    for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) {
            const Vec3& c = P[st.index[4 * b + a]];
            pos += (bu.value[a] * bv.value[b]) * c;
            l.du += (nu * bu.d1[a] * bv.value[b]) * c;
            l.dv += (nv * bu.value[a] * bv.d1[b]) * c;
            l.duu += (nu * nu * bu.d2[a] * bv.value[b]) * c;
            l.duv += (nu * nv * bu.d1[a] * bv.d1[b]) * c;
            l.dvv += (nv * nv * bu.value[a] * bv.d2[b]) * c;
        }
    l.r = pos - p;
    l.f = 0.5 * l.r.squaredNorm();
    return l;
}

}  // namespace

ClosestParameterFinder::ClosestParameterFinder(const TensorSurface& surface, const ClosestParameterOptions& options)
    : surface_(surface), options_(options) {
    const SurfaceDomain& d = surface_.domain();
    std::vector<double> us, vs;
    const int nu = std::max(options_.gridU, 2), nv = std::max(options_.gridV, 1);
    for (int i = 0; i < nu; ++i) us.push_back(d.periodicU ? double(i) / nu : double(i) / (nu - 1));
    for (int j = 0; j <= nv; ++j) vs.push_back(double(j) / nv);
    gridPoints_.resize(us.size() * vs.size());
    surface_.evaluateGrid(us, vs, gridPoints_.data(), nullptr);
    gridUV_.reserve(gridPoints_.size());
    for (double v : vs)
        for (double u : us) gridUV_.emplace_back(u, v);
}

ClosestParameterResult ClosestParameterFinder::polish(const Vec3& p, const Vec2& start) const {
    const SurfaceDomain& d = surface_.domain();
    // Back into the domain; a step over a closed crown's pole continues on the far side (u + 1/2),
    // as the crown's control rows mirror across it.
    auto normalise = [&](Vec2 uv) {
        if (d.closedCrown && uv.y() > 1.0) {
            uv.y() = std::max(2.0 - uv.y(), 0.0);
            uv.x() += 0.5;
        }
        if (d.periodicU)
            uv.x() -= std::floor(uv.x());
        else
            uv.x() = std::clamp(uv.x(), 0.0, 1.0);
        uv.y() = std::clamp(uv.y(), 0.0, 1.0);
        return uv;
    };
    Vec2 uv = normalise(start);
    Local cur = local(surface_, p, uv);
    double lambda = 0.0;
    int it = 0;
    bool converged = false;
    for (; it < options_.maxIterations && !converged; ++it) {
        const Vec2 g(cur.du.dot(cur.r), cur.dv.dot(cur.r));
        Eigen::Matrix2d H;
        H << cur.du.dot(cur.du) + cur.duu.dot(cur.r), cur.du.dot(cur.dv) + cur.duv.dot(cur.r),
            cur.du.dot(cur.dv) + cur.duv.dot(cur.r), cur.dv.dot(cur.dv) + cur.dvv.dot(cur.r);
        const double scale = std::max(H.trace(), 1e-12);
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(H, Eigen::EigenvaluesOnly);
        const double minEig = eig.eigenvalues()(0);
        if (minEig <= 1e-9 * scale) lambda = std::max(lambda, 1e-6 * scale - minEig);
        bool accepted = false;
        for (int tries = 0; tries < 30; ++tries) {
            Vec2 step = -(H + lambda * Eigen::Matrix2d::Identity()).ldlt().solve(g);
            const double len = step.cwiseAbs().maxCoeff();
            if (len > 0.1) step *= 0.1 / len;  // a step never crosses more than a tenth of the domain
            const Vec2 next = normalise(uv + step);
            Vec2 moved = next - uv;
            if (d.periodicU) moved.x() -= std::round(moved.x());
            // Converged when the step, or what is left of it at the domain's open edge, is below tolerance.
            if (std::min(step.cwiseAbs().maxCoeff(), moved.cwiseAbs().maxCoeff()) < options_.tolerance) {
                converged = true;
                accepted = true;
                break;
            }
            const Local trial = local(surface_, p, next);
            if (trial.f <= cur.f) {
                uv = next;
                cur = trial;
                lambda = lambda < 1e-12 * scale ? 0.0 : 0.1 * lambda;
                accepted = true;
                break;
            }
            lambda = lambda == 0.0 ? 1e-6 * scale : lambda * 10.0;
        }
        if (!accepted) {
            converged = true;  // no decrease possible: a minimum to round-off
            break;
        }
    }
    ClosestParameterResult out;
    out.uv = uv;
    out.point = cur.r + p;
    out.distance = cur.r.norm();
    out.iterations = it;
    out.converged = converged;
    return out;
}

ClosestParameterResult ClosestParameterFinder::find(const Vec3& p) const {
    const int starts = std::max(options_.starts, 1);
    // The `starts` nearest grid samples (a partial selection over the grid).
    std::vector<std::pair<double, int>> best;
    best.reserve(starts + 1);
    for (int k = 0; k < static_cast<int>(gridPoints_.size()); ++k) {
        const double d2 = (gridPoints_[k] - p).squaredNorm();
        if (static_cast<int>(best.size()) < starts || d2 < best.back().first) {
            best.emplace_back(d2, k);
            std::sort(best.begin(), best.end());
            if (static_cast<int>(best.size()) > starts) best.pop_back();
        }
    }
    ClosestParameterResult winner;
    winner.distance = std::numeric_limits<double>::infinity();
    for (const auto& [d2, k] : best) {
        const ClosestParameterResult r = polish(p, gridUV_[k]);
        if (r.distance < winner.distance) winner = r;
    }
    return winner;
}

ClosestParameterResult closestParameter(const HierarchicalSurface& surface, const Vec3& point,
                                        const ClosestParameterOptions& options) {
    return ClosestParameterFinder(surface, options).find(point);
}

}  // namespace likeness::spline

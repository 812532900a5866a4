#include "methods/head_level_system.h"

#include <string>

#include "core/error.h"

namespace likeness::methods {

HeadLevelSystem headLevelSystem(const spline::HierarchicalSurface& s, int level, const std::vector<Vec2>& uv,
                                double smoothness, double damping) {
    using Sparse = HeadLevelSystem::Sparse;
    HeadLevelSystem sys;
    sys.level = level;
    sys.unknowns = s.dofCount(level);
    const int n = sys.unknowns;
    if (n == 0) return sys;
    std::vector<Eigen::Triplet<double>> a, g;
    a.reserve(uv.size() * 16);
    int rows = 0;
    for (std::size_t i = 0; i < uv.size(); ++i) {
        const spline::DofStencil st = s.dofStencil(level, uv[i].x(), uv[i].y(), false);
        if (st.count == 0) continue;
        for (int k = 0; k < st.count; ++k) a.emplace_back(rows, st.dof[k], st.w[k]);
        sys.sampleOfRow.push_back(static_cast<int>(i));
        ++rows;
    }
    if (rows == 0) return sys;
    const spline::SurfaceDomain& d = s.domain(level);
    const double hu = 1.0 / d.cellsU, hv = 1.0 / d.cellsV;
    int q = 0;
    for (int cv = 0; cv < d.cellsV; ++cv)
        for (int cu = 0; cu < d.cellsU; ++cu)
            for (double su : {0.25, 0.75})
                for (double sv : {0.25, 0.75}) {
                    const spline::DofStencil st = s.dofStencil(level, (cu + su) * hu, (cv + sv) * hv);
                    if (st.count == 0) continue;
                    for (int k = 0; k < st.count; ++k) {
                        g.emplace_back(2 * q, st.dof[k], hu * st.wu[k]);
                        g.emplace_back(2 * q + 1, st.dof[k], hv * st.wv[k]);
                    }
                    ++q;
                }
    sys.data = Sparse(rows, n);
    sys.data.setFromTriplets(a.begin(), a.end());
    sys.membrane = Sparse(std::max(2 * q, 1), n);
    sys.membrane.setFromTriplets(g.begin(), g.end());
    sys.dataScale = 1.0 / rows;
    sys.membraneScale = smoothness / (4.0 * d.cellsU * d.cellsV);
    Sparse N = Sparse(sys.data.transpose() * sys.data) * sys.dataScale +
               Sparse(sys.membrane.transpose() * sys.membrane) * sys.membraneScale;
    double meanDiag = 0.0;
    for (int k = 0; k < n; ++k) meanDiag += N.coeff(k, k);
    meanDiag /= n;
    Sparse I(n, n);
    I.setIdentity();
    N += I * (damping * meanDiag);
    sys.normal = std::make_shared<Eigen::SimplicialLDLT<Sparse>>(N);
    if (sys.normal->info() != Eigen::Success)
        throw Error("head fit: the level " + std::to_string(level) + " system is singular");
    return sys;
}

Eigen::MatrixXd HeadLevelSystem::solve(const Eigen::MatrixXd& residual, const Eigen::MatrixXd* current) const {
    Eigen::MatrixXd rhs = (data.transpose() * residual) * dataScale;
    if (current) rhs -= (membrane.transpose() * (membrane * *current)) * membraneScale;
    return normal->solve(rhs);
}

}  // namespace likeness::methods

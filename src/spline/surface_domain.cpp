#include "spline/surface_domain.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "core/error.h"
#include "spline/cubic_basis.h"

namespace likeness::spline {
namespace {

// floor(t) for finite |t| < 2^31, without a library call.
int floorToInt(double t) {
    const int i = static_cast<int>(t);
    return t < i ? i - 1 : i;
}

// Cell index and local coordinate of knot-unit parameter t on `cells` cells.
void locate(double t, int cells, bool periodic, int& cell, double& s) {
    if (periodic) {
        cell = floorToInt(t);
        s = t - cell;
        if (s >= 1.0) {  // guard rounding of t just below an integer
            s -= 1.0;
            ++cell;
        }
        cell = wrapIndex(cell, cells);
        return;
    }
    cell = std::clamp(floorToInt(t), 0, cells - 1);
    s = t - cell;
}

}  // namespace

int SurfaceDomain::storageIndex(int i, int j) const {
    assert(j >= -1 && j <= cellsV + 1);
    if (closedCrown && j == cellsV + 1) {
        j = cellsV - 1;
        i += cellsU / 2;
    }
    const int col = periodicU ? wrapIndex(i, cellsU) : i + 1;
    assert(col >= 0 && col < columns());
    return (j + 1) * columns() + col;
}

std::array<int, 2> SurfaceDomain::logicalIndex(int storage) const {
    const int col = storage % columns();
    const int row = storage / columns();
    return {periodicU ? col : col - 1, row - 1};
}

std::array<double, 2> SurfaceDomain::greville(int i, int j) const {
    double u = static_cast<double>(i) / cellsU;
    if (periodicU) u -= std::floor(u);
    return {u, static_cast<double>(j) / cellsV};
}

SurfaceDomain SurfaceDomain::refined() const {
    SurfaceDomain d = *this;
    d.cellsU *= 2;
    d.cellsV *= 2;
    return d;
}

void SurfaceDomain::validate() const {
    if (cellsU < (periodicU ? 4 : 1) || cellsV < 2)
        throw Error("surface domain: needs at least " + std::string(periodicU ? "4" : "1") +
                    " cells around and 2 cells up, got " + std::to_string(cellsU) + "x" + std::to_string(cellsV));
    if (closedCrown && (!periodicU || cellsU % 2 != 0 || cellsU < 8))
        throw Error("surface domain: a closed crown needs periodic u and an even number of cells around (>= 8), got " +
                    std::to_string(cellsU));
}

StencilCell stencilCell(const SurfaceDomain& d, double u, double v) {
    StencilCell c;
    locate(u * d.cellsU, d.cellsU, d.periodicU, c.cu, c.su);
    locate(v * d.cellsV, d.cellsV, false, c.cv, c.sv);
    return c;
}

Stencil makeStencil(const SurfaceDomain& d, double u, double v, bool derivatives) {
    const StencilCell cell = stencilCell(d, u, v);
    Stencil st;
    st.count = 16;
    if (!derivatives) {
        const std::array<double, 4> bu = cubicValues(cell.su), bv = cubicValues(cell.sv);
        forStencilPoints(d, cell, [&](int k, int index, int a, int b) {
            st.index[k] = index;
            st.w[k] = bu[a] * bv[b];
        });
        return st;
    }
    const CubicWeights bu = cubicWeights(cell.su);
    const CubicWeights bv = cubicWeights(cell.sv);
    double wu[4], wv[4];
    for (int a = 0; a < 4; ++a) {
        wu[a] = bu.d1[a] * d.cellsU;
        wv[a] = bv.d1[a] * d.cellsV;
    }
    forStencilPoints(d, cell, [&](int k, int index, int a, int b) {
        st.index[k] = index;
        st.w[k] = bu.value[a] * bv.value[b];
        st.wu[k] = wu[a] * bv.value[b];
        st.wv[k] = bu.value[a] * wv[b];
        st.wuv[k] = wu[a] * wv[b];
    });
    return st;
}

}  // namespace likeness::spline

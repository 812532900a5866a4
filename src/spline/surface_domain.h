#pragma once
// The knot grid of one level of a uniform bicubic surface and how its control points are indexed.
//
// Parameters: u in [0,1) around the head (periodic) or [0,1] (open), v in [0,1] from the neck
// (v = 0, an open boundary) to the crown (v = 1). Knot units: t_u = u * cellsU, t_v = v * cellsV.
// Logical control indices: column i in [0, cellsU) when periodic, [-1, cellsU+1] when open;
// row j in [-1, cellsV+1]. Control point (i,j) has its Greville parameter at (i/cellsU, j/cellsV).
//
// A closed crown (requires periodic u, an even cellsU >= 8) makes v = 1 a pole: row cellsV is
// collapsed to one point, and row cellsV+1 is not stored but mirrors row cellsV-1 across the pole,
// P(i, cellsV+1) = P(i + cellsU/2, cellsV-1), as the control net of a sphere continues over its top.

#include <array>
#include <cstddef>

namespace likeness::spline {

struct SurfaceDomain {
    int cellsU = 8;
    int cellsV = 8;
    bool periodicU = true;
    bool closedCrown = true;

    // Stored control grid: columns x rows, storage index = row * columns() + column.
    int columns() const { return periodicU ? cellsU : cellsU + 3; }
    int rows() const { return closedCrown ? cellsV + 2 : cellsV + 3; }
    std::size_t size() const { return static_cast<std::size_t>(columns()) * static_cast<std::size_t>(rows()); }

    // Storage index of logical (i, j); handles the periodic wrap and the crown mirror.
    // Precondition: j in [-1, cellsV+1]; i in range for open u.
    int storageIndex(int i, int j) const;
    // Logical (i, j) of a storage index (the stored representative, never a mirrored row).
    std::array<int, 2> logicalIndex(int storage) const;
    // Greville parameter (u, v) of logical (i, j).
    std::array<double, 2> greville(int i, int j) const;

    // The domain of the next level: knot spacing halved in both directions.
    SurfaceDomain refined() const;

    bool operator==(const SurfaceDomain&) const = default;

    // Throws Error when the combination is not supported (e.g. crown without periodic u).
    void validate() const;
};

// i modulo n in [0, n), for n > 0; cheap for i within one period of the range (the usual case).
inline int wrapIndex(int i, int n) {
    if (i >= 0 && i < n) return i;
    if (i < 0 && i >= -n) return i + n;
    if (i >= n && i < 2 * n) return i - n;
    const int r = i % n;
    return r < 0 ? r + n : r;
}

// The (up to 16) control points acting at one parameter, with the weights of position and
// of the first and mixed derivatives with respect to u and v (not knot units).
struct Stencil {
    int count = 0;
    std::array<int, 16> index{};  // storage indices (mirrored rows already mapped)
    std::array<double, 16> w{}, wu{}, wv{}, wuv{};
};

// The knot cell (cu, cv) whose polynomial makeStencil evaluates at (u, v), and the local coordinates
// there; its stencil reads logical control points cu-1 .. cu+2 x cv-1 .. cv+2.
struct StencilCell {
    int cu = 0, cv = 0;
    double su = 0.0, sv = 0.0;
};
StencilCell stencilCell(const SurfaceDomain& domain, double u, double v);

// Calls visit(k, storage index, a, b) for the 16 control points (a, b in 0..3: logical cu-1+a, cv-1+b)
// of a stencil cell, in stencil order k = 4 b + a, mapping the periodic wrap and the crown mirror.
template <typename Visit>
void forStencilPoints(const SurfaceDomain& domain, const StencilCell& cell, Visit visit);

// Builds the stencil of `domain` at (u, v). u wraps when periodic; parameters outside the domain
// extrapolate the nearest cell's polynomial (used for Greville points of boundary rows). Without
// `derivatives` only the position weights w are filled (the others stay zero).
Stencil makeStencil(const SurfaceDomain& domain, double u, double v, bool derivatives = true);

template <typename Visit>
void forStencilPoints(const SurfaceDomain& d, const StencilCell& cell, Visit visit) {
    const int cols = d.columns();
    int col[4], mirrored[4];
    for (int a = 0; a < 4; ++a) {
        const int i = cell.cu - 1 + a;
        col[a] = d.periodicU ? wrapIndex(i, d.cellsU) : i + 1;
        mirrored[a] = d.periodicU ? wrapIndex(i + d.cellsU / 2, d.cellsU) : col[a];
    }
    for (int b = 0; b < 4; ++b) {
        int j = cell.cv - 1 + b;
        const int* cs = col;
        if (d.closedCrown && j == d.cellsV + 1) {
            j = d.cellsV - 1;
            cs = mirrored;
        }
        const int rowBase = (j + 1) * cols;
        for (int a = 0; a < 4; ++a) visit(4 * b + a, rowBase + cs[a], a, b);
    }
}

}  // namespace likeness::spline

#include "spline/tessellate.h"

#include "core/error.h"

namespace likeness::spline {

mesh::TriangleMesh tessellate(const TensorSurface& surface, const TessellationOptions& options) {
    const SurfaceDomain& d = surface.domain();
    if (options.samplesU < (d.periodicU ? 3 : 1) || options.samplesV < 1)
        throw Error("tessellate: resolution " + std::to_string(options.samplesU) + "x" +
                    std::to_string(options.samplesV) + " is too small");
    const int nu = options.samplesU;
    const int nv = options.samplesV;
    const int cols = d.periodicU ? nu : nu + 1;           // vertices per ring
    const int ringRows = d.closedCrown ? nv : nv + 1;     // rows of rings (the crown adds a pole)
    std::vector<double> us(cols), vs(ringRows);
    for (int a = 0; a < cols; ++a) us[a] = static_cast<double>(a) / nu;
    for (int b = 0; b < ringRows; ++b) vs[b] = static_cast<double>(b) / nv;
    std::vector<SurfacePoint> grid;
    surface.evaluateGrid(us, vs, grid);

    mesh::TriangleMesh m;
    const std::size_t nVerts = grid.size() + (d.closedCrown ? 1 : 0);
    m.positions.reserve(nVerts);
    m.uvs.reserve(nVerts);
    if (options.normals) m.normals.reserve(nVerts);
    for (int b = 0; b < ringRows; ++b)
        for (int a = 0; a < cols; ++a) {
            const SurfacePoint& sp = grid[static_cast<std::size_t>(b) * cols + a];
            m.positions.push_back(sp.position);
            m.uvs.emplace_back(us[a], vs[b]);
            if (options.normals) m.normals.push_back(sp.normal);
        }
    int pole = -1;
    if (d.closedCrown) {
        const SurfacePoint sp = surface.evaluate(0.0, 1.0);
        pole = static_cast<int>(m.positions.size());
        m.positions.push_back(sp.position);
        m.uvs.emplace_back(0.0, 1.0);
        if (options.normals) m.normals.push_back(sp.normal);
    }
    auto id = [&](int a, int b) { return b * cols + (d.periodicU ? a % nu : a); };
    const int quadCols = nu;
    m.faces.reserve(static_cast<std::size_t>(quadCols) * nv * 2);
    for (int b = 0; b + 1 < ringRows; ++b)
        for (int a = 0; a < quadCols; ++a) {
            const int p00 = id(a, b), p10 = id(a + 1, b), p11 = id(a + 1, b + 1), p01 = id(a, b + 1);
            m.faces.emplace_back(p00, p10, p11);
            m.faces.emplace_back(p00, p11, p01);
        }
    if (d.closedCrown)
        for (int a = 0; a < quadCols; ++a) m.faces.emplace_back(id(a, ringRows - 1), id(a + 1, ringRows - 1), pole);
    return m;
}

mesh::TriangleMesh tessellate(const HierarchicalSurface& surface, const TessellationOptions& options) {
    return tessellate(surface.flattened(), options);
}

}  // namespace likeness::spline

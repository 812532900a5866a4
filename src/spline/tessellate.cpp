#include "spline/tessellate.h"

#include "core/error.h"

namespace likeness::spline {

void tessellate(const TensorSurface& surface, const TessellationOptions& options, mesh::TriangleMesh& m) {
    const SurfaceDomain& d = surface.domain();
    if (options.samplesU < (d.periodicU ? 3 : 1) || options.samplesV < 1)
        throw Error("tessellate: resolution " + std::to_string(options.samplesU) + "x" +
                    std::to_string(options.samplesV) + " is too small");
    const int nu = options.samplesU;
    const int nv = options.samplesV;
    const int cols = d.periodicU ? nu : nu + 1;           // vertices per ring
    const int ringRows = d.closedCrown ? nv : nv + 1;     // rows of rings (the crown adds a pole)
    thread_local std::vector<double> us, vs;
    us.resize(cols);
    vs.resize(ringRows);
    for (int a = 0; a < cols; ++a) us[a] = static_cast<double>(a) / nu;
    for (int b = 0; b < ringRows; ++b) vs[b] = static_cast<double>(b) / nv;
    const std::size_t gridSize = static_cast<std::size_t>(cols) * ringRows;
    const std::size_t nVerts = gridSize + (d.closedCrown ? 1 : 0);
    m.positions.resize(nVerts);
    m.uvs.resize(nVerts);
    m.normals.resize(options.normals ? nVerts : 0);
    surface.evaluateGrid(us, vs, m.positions.data(), options.normals ? m.normals.data() : nullptr);
    for (int b = 0; b < ringRows; ++b)
        for (int a = 0; a < cols; ++a) m.uvs[static_cast<std::size_t>(b) * cols + a] = Vec2(us[a], vs[b]);
    const int pole = static_cast<int>(gridSize);
    if (d.closedCrown) {
        const SurfacePoint sp = surface.evaluate(0.0, 1.0);
        m.positions[pole] = sp.position;
        m.uvs[pole] = Vec2(0.0, 1.0);
        if (options.normals) m.normals[pole] = sp.normal;
    }
    auto id = [&](int a, int b) { return b * cols + (d.periodicU ? a % nu : a); };
    m.faces.resize(static_cast<std::size_t>(nu) * (ringRows - 1) * 2 + (d.closedCrown ? nu : 0));
    std::size_t f = 0;
    for (int b = 0; b + 1 < ringRows; ++b)
        for (int a = 0; a < nu; ++a) {
            const int p00 = id(a, b), p10 = id(a + 1, b), p11 = id(a + 1, b + 1), p01 = id(a, b + 1);
            m.faces[f++] = Eigen::Vector3i(p00, p10, p11);
            m.faces[f++] = Eigen::Vector3i(p00, p11, p01);
        }
    if (d.closedCrown)
        for (int a = 0; a < nu; ++a) m.faces[f++] = Eigen::Vector3i(id(a, ringRows - 1), id(a + 1, ringRows - 1), pole);
}

mesh::TriangleMesh tessellate(const TensorSurface& surface, const TessellationOptions& options) {
    mesh::TriangleMesh m;
    tessellate(surface, options, m);
    return m;
}

mesh::TriangleMesh tessellate(const HierarchicalSurface& surface, const TessellationOptions& options) {
    return tessellate(surface.flattened(), options);
}

}  // namespace likeness::spline

// M. Garland, P. Heckbert, "Surface simplification using quadric error metrics", SIGGRAPH 1997,
// as implemented by meshoptimizer's meshopt_simplify (which keeps the vertex positions it does not
// collapse, so the result indexes a subset of the input vertices).
#include "mesh/decimate.h"

#include <cstdint>

#include <meshoptimizer.h>

#include "mesh/remove_degenerate_faces.h"
#include "mesh/remove_unreferenced_vertices.h"
#include "mesh/weld_vertices.h"

namespace likeness::mesh {

DecimateResult decimate(const TriangleMesh& mesh, const DecimateOptions& options) {
    DecimateResult result;
    result.mesh = mesh;
    TriangleMesh& m = result.mesh;
    weldVertices(m, options.weldTolerance);
    removeDegenerateFaces(m);
    std::vector<float> positions;
    positions.reserve(3 * m.positions.size());
    for (const Vec3& p : m.positions)
        for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(p[k]));
    std::vector<unsigned int> indices;
    indices.reserve(3 * m.faces.size());
    for (const auto& f : m.faces)
        for (int k = 0; k < 3; ++k) indices.push_back(static_cast<unsigned int>(f[k]));
    if (m.faces.size() > options.targetFaces && !m.positions.empty()) {
        std::vector<unsigned int> simplified(indices.size());
        float error = 0.0f;
        const std::size_t count =
            meshopt_simplify(simplified.data(), indices.data(), indices.size(), positions.data(), m.positions.size(),
                             3 * sizeof(float), 3 * options.targetFaces, static_cast<float>(options.maxRelativeError),
                             options.lockBoundary ? static_cast<unsigned>(meshopt_SimplifyLockBorder) : 0u, &error);
        m.faces.resize(count / 3);
        for (std::size_t i = 0; i < count / 3; ++i)
            m.faces[i] = Eigen::Vector3i(static_cast<int>(simplified[3 * i]), static_cast<int>(simplified[3 * i + 1]),
                                         static_cast<int>(simplified[3 * i + 2]));
        result.relativeError = error;
        result.errorMm = error * meshopt_simplifyScale(positions.data(), m.positions.size(), 3 * sizeof(float));
    }
    removeUnreferencedVertices(m);
    if (!m.normals.empty()) m.computeVertexNormals();
    result.faces = m.faces.size();
    return result;
}

}  // namespace likeness::mesh

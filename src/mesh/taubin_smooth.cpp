// G. Taubin, "A signal processing approach to fair surface design", SIGGRAPH 1995:
// alternate x <- x + lambda L(x) and x <- x + mu L(x), with L(x_i) = mean_{j in N(i)} x_j - x_i.
#include "mesh/taubin_smooth.h"

#include "mesh/vertex_adjacency.h"

namespace likeness::mesh {

void taubinSmooth(TriangleMesh& mesh, const TaubinOptions& options) {
    const std::size_t n = mesh.positions.size();
    const VertexAdjacency adjacency = vertexAdjacency(mesh);
    std::vector<Vec3> delta(n);
    const auto step = [&](double factor) {
        for (std::size_t i = 0; i < n; ++i) {
            const std::span<const int> ring = adjacency.of(static_cast<int>(i));
            if ((options.keepBoundaryFixed && adjacency.boundary[i]) || ring.empty()) {
                delta[i].setZero();
                continue;
            }
            Vec3 mean = Vec3::Zero();
            for (int j : ring) mean += mesh.positions[j];
            delta[i] = mean / static_cast<double>(ring.size()) - mesh.positions[i];
        }
        for (std::size_t i = 0; i < n; ++i) mesh.positions[i] += factor * delta[i];
    };
    for (int it = 0; it < options.iterations; ++it) {
        step(options.lambda);
        step(options.mu);
    }
    if (!mesh.normals.empty()) mesh.computeVertexNormals();
}

}  // namespace likeness::mesh

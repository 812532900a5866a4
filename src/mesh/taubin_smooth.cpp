// G. Taubin, "A signal processing approach to fair surface design", SIGGRAPH 1995:
// alternate x <- x + lambda L(x) and x <- x + mu L(x), with L(x_i) = mean_{j in N(i)} x_j - x_i.
#include "mesh/taubin_smooth.h"

#include <algorithm>
#include <map>

namespace likeness::mesh {

void taubinSmooth(TriangleMesh& mesh, const TaubinOptions& options) {
    const std::size_t n = mesh.positions.size();
    // Undirected edges with their face counts: neighbours for L, and count 1 marks the boundary.
    std::map<std::pair<int, int>, int> edges;
    for (const auto& f : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            const int a = f[k], b = f[(k + 1) % 3];
            if (a != b) ++edges[{std::min(a, b), std::max(a, b)}];
        }
    std::vector<int> offset(n + 1, 0);
    std::vector<char> fixed(n, 0);
    for (const auto& [e, count] : edges) {
        ++offset[e.first + 1];
        ++offset[e.second + 1];
        if (count == 1 && options.keepBoundaryFixed) fixed[e.first] = fixed[e.second] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
    std::vector<int> neighbours(offset[n]);
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (const auto& [e, count] : edges) {
        neighbours[fill[e.first]++] = e.second;
        neighbours[fill[e.second]++] = e.first;
    }
    std::vector<Vec3> delta(n);
    const auto step = [&](double factor) {
        for (std::size_t i = 0; i < n; ++i) {
            const int begin = offset[i], end = offset[i + 1];
            if (fixed[i] || begin == end) {
                delta[i].setZero();
                continue;
            }
            Vec3 mean = Vec3::Zero();
            for (int j = begin; j < end; ++j) mean += mesh.positions[neighbours[j]];
            delta[i] = mean / (end - begin) - mesh.positions[i];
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

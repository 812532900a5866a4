#include "mesh/vertex_adjacency.h"

#include <algorithm>
#include <cstdint>

namespace likeness::mesh {

VertexAdjacency vertexAdjacency(const TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    // Every directed half-edge (a, b) as one 64-bit key; a sort groups the rows and counts the faces
    // of each undirected edge (one face: boundary).
    std::vector<std::uint64_t> keys;
    keys.reserve(6 * mesh.faces.size());
    for (const Vec3i& f : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            const auto a = static_cast<std::uint64_t>(f[k]), b = static_cast<std::uint64_t>(f[(k + 1) % 3]);
            if (a == b) continue;
            keys.push_back(a << 32 | b);
            keys.push_back(b << 32 | a);
        }
    std::sort(keys.begin(), keys.end());
    VertexAdjacency adj;
    adj.offsets.assign(n + 1, 0);
    adj.boundary.assign(n, 0);
    adj.neighbours.reserve(keys.size() / 2 + n);
    for (std::size_t i = 0; i < keys.size();) {
        std::size_t j = i + 1;
        while (j < keys.size() && keys[j] == keys[i]) ++j;
        const int a = static_cast<int>(keys[i] >> 32), b = static_cast<int>(keys[i] & 0xffffffffu);
        adj.neighbours.push_back(b);
        ++adj.offsets[a + 1];
        if (j - i == 1) adj.boundary[a] = adj.boundary[b] = 1;  // the key repeats once per face of the edge
        i = j;
    }
    for (std::size_t v = 0; v < n; ++v) adj.offsets[v + 1] += adj.offsets[v];
    return adj;
}

VertexFaces vertexFaces(const TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    VertexFaces vf;
    vf.offsets.assign(n + 1, 0);
    const auto corners = [&](const Vec3i& f, auto&& visit) {
        for (int k = 0; k < 3; ++k)
            if ((k == 0 || f[k] != f[0]) && (k < 2 || f[k] != f[1])) visit(f[k]);
    };
    for (const Vec3i& f : mesh.faces) corners(f, [&](int v) { ++vf.offsets[static_cast<std::size_t>(v) + 1]; });
    for (std::size_t v = 0; v < n; ++v) vf.offsets[v + 1] += vf.offsets[v];
    vf.faces.resize(static_cast<std::size_t>(vf.offsets[n]));
    std::vector<int> fill(vf.offsets.begin(), vf.offsets.end() - 1);
    for (std::size_t i = 0; i < mesh.faces.size(); ++i)
        corners(mesh.faces[i], [&](int v) {
            vf.faces[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<int>(i);
        });
    return vf;
}

}  // namespace likeness::mesh

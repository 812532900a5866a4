#include "mesh/remove_unreferenced_vertices.h"

namespace likeness::mesh {

std::size_t removeUnreferencedVertices(TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    std::vector<int> remap(n, -1);
    for (const auto& f : mesh.faces)
        for (int k = 0; k < 3; ++k) remap[f[k]] = 0;
    int next = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (remap[i] == 0) remap[i] = next++;
    if (static_cast<std::size_t>(next) == n) return 0;
    const bool normals = mesh.normals.size() == n, uvs = mesh.uvs.size() == n;
    const bool colors = mesh.colors.size() == n;
    for (std::size_t i = 0; i < n; ++i) {
        if (remap[i] < 0) continue;
        mesh.positions[remap[i]] = mesh.positions[i];
        if (normals) mesh.normals[remap[i]] = mesh.normals[i];
        if (uvs) mesh.uvs[remap[i]] = mesh.uvs[i];
        if (colors) mesh.colors[remap[i]] = mesh.colors[i];
    }
    mesh.positions.resize(next);
    if (normals) mesh.normals.resize(next);
    if (uvs) mesh.uvs.resize(next);
    if (colors) mesh.colors.resize(next);
    for (auto& f : mesh.faces)
        for (int k = 0; k < 3; ++k) f[k] = remap[f[k]];
    return n - static_cast<std::size_t>(next);
}

}  // namespace likeness::mesh

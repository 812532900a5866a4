#include "mesh/connected_components.h"

#include <algorithm>
#include <numeric>

#include "mesh/remove_unreferenced_vertices.h"

namespace likeness::mesh {
namespace {

int findRoot(std::vector<int>& parent, int v) {
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];  // path halving
        v = parent[v];
    }
    return v;
}

void keepFaces(TriangleMesh& mesh, const std::vector<char>& keep) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < mesh.faces.size(); ++i)
        if (keep[i]) mesh.faces[out++] = mesh.faces[i];
    mesh.faces.resize(out);
    removeUnreferencedVertices(mesh);
}

}  // namespace

Components connectedComponents(const TriangleMesh& mesh) {
    std::vector<int> parent(mesh.positions.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (const auto& f : mesh.faces)
        for (int k = 1; k < 3; ++k) {
            const int a = findRoot(parent, f[0]), b = findRoot(parent, f[k]);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    std::vector<int> rootId(mesh.positions.size(), -1);
    std::vector<std::size_t> counts;
    Components c;
    c.faceComponent.resize(mesh.faces.size());
    for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
        const int r = findRoot(parent, mesh.faces[i][0]);
        if (rootId[r] < 0) {
            rootId[r] = static_cast<int>(counts.size());
            counts.push_back(0);
        }
        c.faceComponent[i] = rootId[r];
        ++counts[rootId[r]];
    }
    // Renumber by decreasing size (ties by first appearance) so that id 0 is the largest.
    std::vector<int> order(counts.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return counts[a] > counts[b]; });
    std::vector<int> rank(counts.size());
    for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = static_cast<int>(r);
    for (int& id : c.faceComponent) id = rank[id];
    c.sizes.resize(counts.size());
    for (std::size_t r = 0; r < order.size(); ++r) c.sizes[r] = counts[order[r]];
    return c;
}

void keepLargestComponent(TriangleMesh& mesh) {
    const Components c = connectedComponents(mesh);
    std::vector<char> keep(mesh.faces.size());
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = c.faceComponent[i] == 0;
    keepFaces(mesh, keep);
}

void keepComponentsAbove(TriangleMesh& mesh, std::size_t minFaces) {
    const Components c = connectedComponents(mesh);
    std::vector<char> keep(mesh.faces.size());
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = c.sizes[c.faceComponent[i]] >= minFaces;
    keepFaces(mesh, keep);
}

}  // namespace likeness::mesh

#include "mesh/mesh_topology.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace likeness::mesh {
namespace {

struct DirectedEdge {
    int a, b;
};

std::vector<DirectedEdge> directedEdges(const TriangleMesh& mesh) {
    std::vector<DirectedEdge> edges;
    edges.reserve(mesh.faces.size() * 3);
    for (const auto& f : mesh.faces)
        for (int k = 0; k < 3; ++k) edges.push_back({f[k], f[(k + 1) % 3]});
    return edges;
}

}  // namespace

EdgeCounts countEdges(const TriangleMesh& mesh) {
    std::vector<std::pair<std::pair<int, int>, int>> keyed;  // (sorted edge, +1 forward / -1 backward)
    for (const auto& e : directedEdges(mesh))
        keyed.push_back({{std::min(e.a, e.b), std::max(e.a, e.b)}, e.a < e.b ? 1 : -1});
    std::sort(keyed.begin(), keyed.end());
    EdgeCounts counts;
    for (std::size_t i = 0; i < keyed.size();) {
        std::size_t j = i;
        int orientationSum = 0;
        while (j < keyed.size() && keyed[j].first == keyed[i].first) orientationSum += keyed[j++].second;
        const std::size_t n = j - i;
        ++counts.edges;
        if (n == 1) ++counts.boundaryEdges;
        if (n >= 3) ++counts.nonManifoldEdges;
        if (n == 2 && orientationSum != 0) ++counts.inconsistentEdges;
        i = j;
    }
    return counts;
}

bool isClosedOutward(const TriangleMesh& mesh) {
    if (mesh.faces.empty()) return false;
    const EdgeCounts c = countEdges(mesh);
    return c.boundaryEdges == 0 && c.nonManifoldEdges == 0 && c.inconsistentEdges == 0 && mesh.signedVolume() > 0.0;
}

std::vector<std::vector<int>> boundaryLoops(const TriangleMesh& mesh) {
    std::map<std::pair<int, int>, int> count;
    for (const auto& e : directedEdges(mesh)) ++count[{std::min(e.a, e.b), std::max(e.a, e.b)}];
    std::unordered_map<int, int> next;  // boundary edges keep the face's direction
    for (const auto& e : directedEdges(mesh))
        if (count[{std::min(e.a, e.b), std::max(e.a, e.b)}] == 1) next[e.a] = e.b;
    std::vector<std::vector<int>> loops;
    while (!next.empty()) {
        std::vector<int> loop;
        int start = next.begin()->first;
        int v = start;
        while (true) {
            auto it = next.find(v);
            if (it == next.end()) break;
            loop.push_back(v);
            v = it->second;
            next.erase(it);
            if (v == start) break;
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace likeness::mesh

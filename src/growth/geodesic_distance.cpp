// Dijkstra (1959) with a binary heap and lazy deletion, stopped at the radius, plus the triangle update of
// fast marching on triangulated domains (Kimmel & Sethian, "Computing geodesic paths on manifolds", PNAS
// 1998) in its virtual-source form (Novotni & Klein, "Computing geodesic distances on triangular meshes",
// WSCG 2002): when two corners u, v of a face are settled, the face is unfolded into the plane, a source
// is placed at distances d_u and d_v from them on the far side of edge uv, and the third corner w gets
// |w - source| if the straight line from the source to w crosses the edge uv.
#include "growth/geodesic_distance.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace likeness::growth {
namespace {

// The distance at w from settled u, v through their face, or infinity when the unfolded source does not
// see w through the edge uv.
double unfoldedDistance(const Vec3& u, const Vec3& v, const Vec3& w, double du, double dv) {
    const Vec3 e = v - u;
    const double c = e.norm();
    if (!(c > 0.0)) return std::numeric_limits<double>::infinity();
    const Vec3 ex = e / c;
    const Vec3 uw = w - u;
    const double wx = uw.dot(ex);
    const double wy = (uw - wx * ex).norm();
    // Source S in the plane with |S - u| = du, |S - v| = dv, below the edge (y < 0).
    const double sx = (du * du - dv * dv + c * c) / (2.0 * c);
    const double sy2 = du * du - sx * sx;
    if (sy2 < 0.0 || !(wy > 0.0)) return std::numeric_limits<double>::infinity();
    const double sy = -std::sqrt(sy2);
    // Where the line S -> w crosses y = 0: inside [0, c] means the straight path enters through uv.
    const double t = -sy / (wy - sy);
    const double x = sx + t * (wx - sx);
    if (x < 0.0 || x > c) return std::numeric_limits<double>::infinity();
    return std::hypot(wx - sx, wy - sy);
}

}  // namespace

GeodesicDistance::GeodesicDistance(const mesh::TriangleMesh& mesh)
    : mesh_(mesh), adjacency_(mesh::vertexAdjacency(mesh)), faces_(mesh::vertexFaces(mesh)) {}

std::vector<std::pair<int, double>> GeodesicDistance::from(int source, double maxDistance, bool edgesOnly) const {
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    // Tentative distances (infinity: not reached) and settled marks, dense: O(V) to clear, but far faster
    // to read than a hash map once a radius reaches a sizeable part of the mesh.
    std::vector<double> distance(mesh_.vertexCount(), std::numeric_limits<double>::infinity());
    std::vector<char> done(mesh_.vertexCount(), 0);
    std::vector<std::pair<int, double>> settled;
    const auto position = [&](int v) -> const Vec3& { return mesh_.positions[static_cast<std::size_t>(v)]; };
    const auto offer = [&](int w, double d) {
        const auto i = static_cast<std::size_t>(w);
        if (d > maxDistance || done[i] || distance[i] <= d) return;
        distance[i] = d;
        heap.emplace(d, w);
    };
    distance[static_cast<std::size_t>(source)] = 0.0;
    heap.emplace(0.0, source);
    while (!heap.empty()) {
        const auto [d, v] = heap.top();
        heap.pop();
        const auto i = static_cast<std::size_t>(v);
        if (done[i] || d > distance[i]) continue;  // a stale entry
        done[i] = 1;
        settled.emplace_back(v, d);
        for (int w : adjacency_.of(v)) offer(w, d + (position(w) - position(v)).norm());
        if (edgesOnly) continue;
        for (int f : faces_.of(v)) {
            const Vec3i& face = mesh_.faces[static_cast<std::size_t>(f)];
            for (int k = 0; k < 3; ++k) {
                const int u = face[k], w = face[(k + 1) % 3];
                if (u == v || w == v || u == w) continue;
                // u settled, w not: update w through (u, v); and the other way round.
                const bool uDone = done[static_cast<std::size_t>(u)], wDone = done[static_cast<std::size_t>(w)];
                if (uDone && !wDone)
                    offer(w, unfoldedDistance(position(u), position(v), position(w),
                                              distance[static_cast<std::size_t>(u)], d));
                else if (wDone && !uDone)
                    offer(u, unfoldedDistance(position(w), position(v), position(u),
                                              distance[static_cast<std::size_t>(w)], d));
            }
        }
    }
    return settled;
}

}  // namespace likeness::growth

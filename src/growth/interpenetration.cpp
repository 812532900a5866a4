// Two triangles that share no vertex intersect (non-coplanar case) exactly when an edge of one crosses the
// other; so casting every edge as a segment finds every crossing pair (Möller, "A fast triangle-triangle
// intersection test", 1997, states the same reduction). A vertex crossed another part of the mesh when its
// growth path pierces a face it is not part of: the discrete form of a continuous collision check with
// the surface, checked at several instants of the motion.
#include "growth/interpenetration.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <set>

#include "mesh/vertex_adjacency.h"
#include "raycast/ray_scene.h"

namespace likeness::growth {
namespace {

// Segment endpoints within this fraction of the segment are ignored (the faces around the endpoints).
constexpr double kEndMargin = 1e-7;

bool sharesVertex(const Vec3i& f, const Vec3i& g) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (f[i] == g[j]) return true;
    return false;
}

bool hasVertex(const Vec3i& f, int v) {
    return f[0] == v || f[1] == v || f[2] == v;
}

template <class T>
std::vector<T> gather(tbb::enumerable_thread_specific<std::vector<T>>& local) {
    std::vector<T> all;
    for (auto& part : local) all.insert(all.end(), part.begin(), part.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    return all;
}

std::vector<std::pair<int, int>> facePairs(const mesh::TriangleMesh& m, const raycast::RayScene& scene,
                                           const mesh::VertexAdjacency& adj, const mesh::VertexFaces& vf) {
    tbb::enumerable_thread_specific<std::vector<std::pair<int, int>>> local;
    tbb::parallel_for(
        tbb::blocked_range<int>(0, static_cast<int>(m.vertexCount()), 1024), [&](const tbb::blocked_range<int>& r) {
            auto& out = local.local();
            for (int a = r.begin(); a != r.end(); ++a)
                for (int b : adj.of(a)) {
                    if (b < a) continue;
                    const Vec3 d = m.positions[static_cast<std::size_t>(b)] - m.positions[static_cast<std::size_t>(a)];
                    if (!(d.squaredNorm() > 0.0)) continue;
                    raycast::Ray ray{m.positions[static_cast<std::size_t>(a)], d, kEndMargin, 1.0 - kEndMargin};
                    for (const raycast::Hit& h : scene.intersectAll(ray)) {
                        const Vec3i& g = m.faces[static_cast<std::size_t>(h.face)];
                        if (hasVertex(g, a) || hasVertex(g, b)) continue;
                        // The faces along edge (a, b) cross g.
                        for (int f : vf.of(a)) {
                            const Vec3i& face = m.faces[static_cast<std::size_t>(f)];
                            if (!hasVertex(face, b) || sharesVertex(face, g)) continue;
                            out.emplace_back(std::min(f, h.face), std::max(f, h.face));
                        }
                    }
                }
        });
    return gather(local);
}

// Faces of the pairs that already cross before growing, and their vertices: a mesh's own defects (folded
// ears of a scan, say) are left out of the crossing check, as their pairs are left out of the face check.
struct Defects {
    std::vector<char> faces, vertices;
};

Defects defects(const mesh::TriangleMesh& m, const std::vector<std::pair<int, int>>& existing) {
    Defects d{std::vector<char>(m.faceCount(), 0), std::vector<char>(m.vertexCount(), 0)};
    for (const auto& [f, g] : existing)
        for (int face : {f, g}) {
            d.faces[static_cast<std::size_t>(face)] = 1;
            for (int k = 0; k < 3; ++k)
                d.vertices[static_cast<std::size_t>(m.faces[static_cast<std::size_t>(face)][k])] = 1;
        }
    return d;
}

std::vector<int> crossed(std::span<const Vec3> before, const mesh::TriangleMesh& after, const raycast::RayScene& scene,
                         const std::vector<char>* only, const Defects* skip) {
    tbb::enumerable_thread_specific<std::vector<int>> local;
    tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(after.vertexCount()), 1024),
                      [&](const tbb::blocked_range<int>& r) {
                          auto& out = local.local();
                          for (int v = r.begin(); v != r.end(); ++v) {
                              if (only && !(*only)[static_cast<std::size_t>(v)]) continue;
                              if (skip && skip->vertices[static_cast<std::size_t>(v)]) continue;
                              const Vec3& p0 = before[static_cast<std::size_t>(v)];
                              const Vec3 d = after.positions[static_cast<std::size_t>(v)] - p0;
                              if (!(d.squaredNorm() > 0.0)) continue;
                              raycast::Ray ray{p0, d, 0.0, 1.0 - kEndMargin};
                              for (const raycast::Hit& h : scene.intersectAll(ray)) {
                                  if (skip && skip->faces[static_cast<std::size_t>(h.face)]) continue;
                                  if (!hasVertex(after.faces[static_cast<std::size_t>(h.face)], v)) {
                                      out.push_back(v);
                                      break;
                                  }
                              }
                          }
                      });
    return gather(local);
}

// crossed() over the straight motion from `before` to `after` split into `samples` equal intervals, each
// interval's path checked against the mesh at its end: a part that moves through where a vertex used to be
// is not a crossing.
std::vector<int> sweptCrossings(std::span<const Vec3> before, const mesh::TriangleMesh& after, int samples,
                                const Defects* skip) {
    samples = std::max(1, samples);
    mesh::TriangleMesh at = after;
    std::vector<Vec3> previous(before.begin(), before.end());
    std::vector<int> all;
    for (int k = 1; k <= samples; ++k) {
        const double t = static_cast<double>(k) / samples;
        for (std::size_t v = 0; v < at.vertexCount(); ++v)
            at.positions[v] =
                k == samples ? after.positions[v] : Vec3(before[v] + t * (after.positions[v] - before[v]));
        const std::vector<int> part = crossed(previous, at, raycast::RayScene(at), nullptr, skip);
        all.insert(all.end(), part.begin(), part.end());
        previous = at.positions;
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    return all;
}

std::vector<std::pair<int, int>> newPairs(std::vector<std::pair<int, int>> pairs,
                                          const std::vector<std::pair<int, int>>& existing) {
    std::vector<std::pair<int, int>> out;
    std::set_difference(pairs.begin(), pairs.end(), existing.begin(), existing.end(), std::back_inserter(out));
    return out;
}

InterpenetrationReport report(std::vector<std::pair<int, int>> pairs, std::vector<int> vertices) {
    InterpenetrationReport r;
    r.facePairs = std::move(pairs);
    for (const auto& [f, g] : r.facePairs) {
        r.faces.push_back(f);
        r.faces.push_back(g);
    }
    std::sort(r.faces.begin(), r.faces.end());
    r.faces.erase(std::unique(r.faces.begin(), r.faces.end()), r.faces.end());
    r.crossedVertices = std::move(vertices);
    return r;
}

}  // namespace

std::vector<std::pair<int, int>> selfIntersections(const mesh::TriangleMesh& mesh) {
    const raycast::RayScene scene(mesh);
    return facePairs(mesh, scene, mesh::vertexAdjacency(mesh), mesh::vertexFaces(mesh));
}

std::vector<int> crossedVertices(std::span<const Vec3> before, const mesh::TriangleMesh& after, int samples) {
    return sweptCrossings(before, after, samples, nullptr);
}

InterpenetrationReport checkInterpenetration(const mesh::TriangleMesh& before, const mesh::TriangleMesh& after,
                                             int samples) {
    const mesh::VertexAdjacency adj = mesh::vertexAdjacency(after);
    const mesh::VertexFaces vf = mesh::vertexFaces(after);
    const raycast::RayScene beforeScene(before);
    const raycast::RayScene afterScene(after);
    const std::vector<std::pair<int, int>> existing = facePairs(before, beforeScene, adj, vf);
    const Defects skip = defects(before, existing);
    return report(newPairs(facePairs(after, afterScene, adj, vf), existing),
                  sweptCrossings(before.positions, after, samples, &skip));
}

PreventionResult preventInterpenetration(const mesh::TriangleMesh& before, std::span<const Vec3> grown,
                                         const SubstepOptions& options) {
    const std::size_t n = before.vertexCount();
    const mesh::VertexAdjacency adj = mesh::vertexAdjacency(before);
    const mesh::VertexFaces vf = mesh::vertexFaces(before);
    const std::vector<std::pair<int, int>> existing = facePairs(before, raycast::RayScene(before), adj, vf);
    const Defects skip = defects(before, existing);
    PreventionResult result;
    result.mesh = before;
    std::vector<char> frozen(n, 0);
    std::vector<Vec3> current = before.positions;
    const int steps = std::max(1, options.steps);
    for (int s = 1; s <= steps; ++s) {
        const double t = static_cast<double>(s) / steps;
        std::vector<char> moving(n, 0);
        for (std::size_t v = 0; v < n; ++v) {
            if (frozen[v]) continue;
            result.mesh.positions[v] = before.positions[v] + t * (grown[v] - before.positions[v]);
            moving[v] = result.mesh.positions[v] != current[v];
        }
        for (int round = 0; round < std::max(1, options.maxRounds); ++round) {
            const raycast::RayScene scene(result.mesh);
            std::vector<int> offenders = crossed(current, result.mesh, scene, &moving, &skip);
            for (const auto& [f, g] : newPairs(facePairs(result.mesh, scene, adj, vf), existing))
                for (int face : {f, g})
                    for (int k = 0; k < 3; ++k) {
                        const int v = result.mesh.faces[static_cast<std::size_t>(face)][k];
                        if (moving[static_cast<std::size_t>(v)]) offenders.push_back(v);
                    }
            if (offenders.empty()) break;
            for (int v : offenders) {
                const auto i = static_cast<std::size_t>(v);
                result.mesh.positions[i] = current[i];
                frozen[i] = 1;
                moving[i] = 0;
            }
        }
        current = result.mesh.positions;
    }
    double asked = 0.0, applied = 0.0;
    for (std::size_t v = 0; v < n; ++v) {
        asked += (grown[v] - before.positions[v]).norm();
        applied += (result.mesh.positions[v] - before.positions[v]).norm();
        if (frozen[v]) result.frozenVertices.push_back(static_cast<int>(v));
    }
    result.keptFraction = asked > 0.0 ? applied / asked : 1.0;
    if (!result.mesh.normals.empty()) result.mesh.computeVertexNormals();
    result.remaining = checkInterpenetration(before, result.mesh, steps);
    return result;
}

}  // namespace likeness::growth

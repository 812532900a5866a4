// Naive offset baseline (the "skull plus depths" reconstruction): x' = x + d(x) n(x), with d the inverse-
// distance-weighted (Shepard) interpolation of the dowel depths and n the smoothed vertex normal.
#include "evaluation/naive_offset.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "mesh/remove_unreferenced_vertices.h"
#include "mesh/vertex_normals.h"
#include "raycast/ray_scene.h"

namespace likeness::evaluation {
namespace {

// Averages each vertex normal with its edge neighbours' (each edge counted once per face using it).
void smoothNormals(mesh::TriangleMesh& m, int passes) {
    for (int pass = 0; pass < passes; ++pass) {
        std::vector<Vec3> sum = m.normals;
        for (const Vec3i& f : m.faces)
            for (int k = 0; k < 3; ++k) {
                const auto a = static_cast<std::size_t>(f[k]), b = static_cast<std::size_t>(f[(k + 1) % 3]);
                sum[a] += m.normals[b];
                sum[b] += m.normals[a];
            }
        for (std::size_t i = 0; i < sum.size(); ++i) {
            const double len = sum[i].norm();
            m.normals[i] = len > 0.0 ? Vec3(sum[i] / len) : Vec3::Zero();
        }
    }
}

double interpolatedDepth(const Vec3& x, std::span<const OffsetDowel> dowels, double power) {
    double weighted = 0.0, total = 0.0;
    for (const OffsetDowel& d : dowels) {
        const double r = (x - d.position).norm();
        if (r < 1e-9) return d.depth;
        const double w = std::pow(r, -power);
        weighted += w * d.depth;
        total += w;
    }
    return weighted / total;
}

}  // namespace

NaiveOffsetResult naiveOffsetReconstruction(const mesh::TriangleMesh& skull, std::span<const OffsetDowel> dowels,
                                            const NaiveOffsetOptions& options) {
    if (dowels.empty()) throw Error("naive offset: no dowels with depths");
    if (skull.faces.empty()) throw Error("naive offset: the skull mesh has no triangles");
    if (!(options.power > 0.0)) throw Error("naive offset: the inverse-distance power must be positive");
    for (std::size_t i = 0; i < dowels.size(); ++i)
        if (!std::isfinite(dowels[i].depth) || dowels[i].depth < 0.0 || !dowels[i].position.allFinite())
            throw Error("naive offset: dowel " + std::to_string(i) + " has a negative or non-finite depth or position");

    NaiveOffsetResult result;
    mesh::TriangleMesh& m = result.mesh;
    m.positions = skull.positions;
    m.faces = skull.faces;
    mesh::computeAngleWeightedNormals(m);
    smoothNormals(m, options.normalSmoothingPasses);
    if (m.signedVolume() < 0.0)
        for (Vec3& n : m.normals) n = -n;

    std::vector<bool> keep(m.positions.size(), true);
    if (options.outerSurfaceOnly) {
        const raycast::RayScene scene(m);
        std::vector<raycast::Ray> rays(m.positions.size());
        for (std::size_t i = 0; i < rays.size(); ++i) {
            rays[i].origin = m.positions[i];
            rays[i].direction = m.normals[i].norm() > 0.0 ? m.normals[i] : Vec3::UnitZ();
            rays[i].tNear = 1e-2;  // mm: clear of the vertex's own faces in float
        }
        const std::vector<raycast::Hit> hits = scene.intersect(rays);
        for (std::size_t i = 0; i < hits.size(); ++i) keep[i] = !hits[i].hit && m.normals[i].norm() > 0.0;
    }
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        m.positions[i] += interpolatedDepth(m.positions[i], dowels, options.power) * m.normals[i];

    if (options.outerSurfaceOnly) {
        std::vector<Vec3i> faces;
        for (const Vec3i& f : m.faces)
            if (keep[static_cast<std::size_t>(f[0])] && keep[static_cast<std::size_t>(f[1])] &&
                keep[static_cast<std::size_t>(f[2])])
                faces.push_back(f);
        m.faces = std::move(faces);
        result.droppedVertices = mesh::removeUnreferencedVertices(m);
        if (m.faces.empty())
            throw Error("naive offset: no outer skull surface remains (every outward ray meets the skull)");
    }
    return result;
}

}  // namespace likeness::evaluation

// Outer triangles by escaping rays; see outer_surface.h. Rays are cast in rounds: first each side's normal,
// then, for the triangles still enclosed, the tilted rays of the cone, so an open face costs two rays.
#include "evaluation/outer_surface.h"

#include <cmath>
#include <numbers>

#include "mesh/mesh_topology.h"
#include "mesh/remove_unreferenced_vertices.h"
#include "raycast/ray_scene.h"

namespace likeness::evaluation {

mesh::TriangleMesh outerSurface(const mesh::TriangleMesh& mesh, const OuterSurfaceOptions& options,
                                OuterSurfaceReport* report) {
    const std::size_t n = mesh.faces.size();
    // The openings (the neck, a cut) are closed by fans for the rays only, so surfaces inside the head do
    // not see out through them.
    mesh::TriangleMesh closed = mesh;
    for (const std::vector<int>& loop : mesh::boundaryLoops(mesh)) {
        Vec3 centre = Vec3::Zero();
        for (int v : loop) centre += mesh.positions[v];
        const int hub = static_cast<int>(closed.positions.size());
        closed.positions.push_back(centre / static_cast<double>(loop.size()));
        for (std::size_t k = 0; k < loop.size(); ++k)
            closed.faces.emplace_back(loop[k], loop[(k + 1) % loop.size()], hub);
    }
    closed.normals.clear();
    closed.uvs.clear();
    closed.colors.clear();
    const raycast::RayScene scene(closed);
    std::vector<Vec3> centre(n), normal(n);
    std::vector<double> area(n);
    std::vector<char> outer(n, 0), pending(n, 0);
    for (std::size_t f = 0; f < n; ++f) {
        const Vec3& a = mesh.positions[mesh.faces[f][0]];
        const Vec3& b = mesh.positions[mesh.faces[f][1]];
        const Vec3& c = mesh.positions[mesh.faces[f][2]];
        const Vec3 cross = (b - a).cross(c - a);
        area[f] = 0.5 * cross.norm();
        centre[f] = (a + b + c) / 3.0;
        if (area[f] > 0.0) {
            normal[f] = cross.normalized();
            pending[f] = 1;
        }
    }
    // Directions of round r for a normal: r = 0 the normal, r = 1..coneRays tilted around it.
    const double tilt = options.coneDeg * std::numbers::pi / 180.0;
    const auto direction = [&](const Vec3& axis, int r) -> Vec3 {
        if (r == 0) return axis;
        const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
        const double phi = 2.0 * std::numbers::pi * (r - 1) / options.coneRays;
        return std::cos(tilt) * axis + std::sin(tilt) * (std::cos(phi) * e1 + std::sin(phi) * e2);
    };
    std::vector<raycast::Ray> rays;
    std::vector<std::size_t> owner;
    for (int r = 0; r <= options.coneRays; ++r) {
        rays.clear();
        owner.clear();
        for (std::size_t f = 0; f < n; ++f) {
            if (!pending[f]) continue;
            for (double side : {1.0, -1.0}) {
                const Vec3 d = direction(side * normal[f], r);
                raycast::Ray ray;
                ray.origin = centre[f] + options.offsetMm * side * normal[f];
                ray.direction = d;
                rays.push_back(ray);
                owner.push_back(f);
            }
        }
        if (rays.empty()) break;
        const std::vector<raycast::Hit> hits = scene.intersect(rays);
        for (std::size_t k = 0; k < hits.size(); ++k)
            if (!hits[k].hit) {
                outer[owner[k]] = 1;
                pending[owner[k]] = 0;
            }
    }

    mesh::TriangleMesh kept = mesh;
    kept.faces.clear();
    OuterSurfaceReport r;
    r.faces = static_cast<int>(n);
    for (std::size_t f = 0; f < n; ++f) {
        r.area += area[f];
        if (!outer[f]) continue;
        kept.faces.push_back(mesh.faces[f]);
        ++r.outerFaces;
        r.outerArea += area[f];
    }
    mesh::removeUnreferencedVertices(kept);
    if (report) *report = r;
    return kept;
}

}  // namespace likeness::evaluation

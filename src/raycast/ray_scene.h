#pragma once
// Ray casting and closest-point queries on a triangle mesh, accelerated by an Embree BVH.
//
// Precision: Embree works in float, so its raw distances are accurate to ~1e-6 relative (about 0.1 µm
// at 100 mm from the origin). Every answer is refined in double on the face Embree found (Möller–Trumbore
// for rays, Ericson's closest point for points), so distances, points and barycentrics agree with a
// double brute-force loop to 1e-9 relative (tested). What stays float-limited is which face is reported
// where two faces are within ~1e-6 relative of each other along the ray (a ray through a shared edge,
// crossing triangles): either face is then a correct answer. The nearest hit's window [tNear, tFar] is
// applied in float; intersectAll() applies it in double.

#include <memory>
#include <span>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "raycast/closest_point.h"
#include "raycast/hit.h"
#include "raycast/ray.h"

namespace likeness::raycast {

// An immutable BVH over a copy of a mesh. All queries are const and thread-safe.
class RayScene {
public:
    // Copies the mesh (double positions for refinement, float buffers for Embree) and builds the BVH;
    // O(F log F), about 0.3 s per million triangles on one core (tests/bench/raycast_bench.cpp). Throws Error
    // for a mesh without faces, with non-finite positions or out-of-range indices, and for any Embree error.
    explicit RayScene(const mesh::TriangleMesh& mesh);
    ~RayScene();
    RayScene(RayScene&&) noexcept;
    RayScene& operator=(RayScene&&) noexcept;

    std::size_t faceCount() const;

    // ==== rays ====

    // The nearest intersection with tNear <= t <= tFar, or a Hit with hit == false.
    Hit intersect(const Ray& ray) const;
    // Every intersection in [tNear, tFar], sorted by distance. Where the ray crosses a shared edge or
    // vertex, the hits on the faces that meet there (same distance to 1e-9 relative, sharing a vertex) are
    // reported once, as the lowest face index. Relies on Embree's robust (watertight) triangle test.
    std::vector<Hit> intersectAll(const Ray& ray) const;
    // intersect() for each ray, in parallel (TBB).
    std::vector<Hit> intersect(std::span<const Ray> rays) const;

    // ==== points ====

    // The closest point of the surface to `point` (mm).
    ClosestPoint closestPoint(const Vec3& point) const;
    // closestPoint() for each point, in parallel (TBB), visited in Z-curve order of position for cache locality
    // (up to 2^32 points).
    std::vector<ClosestPoint> closestPoints(std::span<const Vec3> points) const;
    // Whether `point` is enclosed by the surface, by the parity of the crossings of a ray from it; meaningful
    // for closed meshes only. Rays passing within ~1e-7 (barycentric) of an edge are recast along another
    // fixed direction. Points on the surface may be reported either way.
    bool isInside(const Vec3& point) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace likeness::raycast

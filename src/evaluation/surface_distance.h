#pragma once
// Area-weighted samples of a surface and their signed distances to another surface, the raw material
// of the evaluation metrics (evaluation.h).

#include <vector>

#include "mesh/triangle_mesh.h"
#include "raycast/ray_scene.h"

namespace likeness::evaluation {

struct SurfaceSampleOptions {
    // Each triangle is split into n x n congruent sub-triangles, n = ceil(longest edge / spacing) (mm, > 0)
    // but at most ceil(sqrt(8 area) / spacing), and sampled at their centroids, each weighted by its area (a
    // midpoint rule whose error shrinks with spacing²). 1 mm gives ~2 samples per mm² on a coarse mesh and
    // one per triangle on a fine one. The area bound keeps a sliver (more than about 4 times longer than
    // wide) from taking (length / spacing)² samples: the count stays proportional to the area.
    double spacing = 1.0;
    int maxSplit = 256;  // cap on n for huge triangles
};

// Points on a surface, each standing for `areas[i]` mm² of it, with the unit normal of its triangle.
struct SurfaceSamples {
    std::vector<Vec3> points;   // #S, mm
    std::vector<Vec3> normals;  // #S unit face normals (winding-oriented)
    std::vector<double> areas;  // #S, mm²; they sum to the mesh area (degenerate triangles give none)
};

// Samples every non-degenerate triangle of `mesh` as described in SurfaceSampleOptions. O(area / spacing²
// + triangles).
SurfaceSamples sampleSurface(const mesh::TriangleMesh& mesh, const SurfaceSampleOptions& options = {});

// Keeps the samples for which keep[i] is true (keep has #S entries).
SurfaceSamples selectSamples(const SurfaceSamples& samples, const std::vector<bool>& keep);

// Which normal decides the sign of a distance: the sample's own (the sample lies on the reference surface)
// or that of the target face nearest to it (the target is the reference surface).
enum class SignFrom { SampleNormal, TargetNormal };

// For each sample, the distance to the closest point of `target` (exact, in double) with a sign: positive
// when the evaluated surface lies outside the reference surface (along its normal), negative inside.
// With SampleNormal the target is the evaluated surface: sign of (closest - sample) . sample normal.
// With TargetNormal the samples are on the evaluated surface: sign of (sample - closest) . target face normal.
// Batched on all cores.
std::vector<double> signedDistances(const SurfaceSamples& samples, const raycast::RayScene& target, SignFrom sign);

}  // namespace likeness::evaluation

#pragma once
// A heat map of the reconstruction error painted on the true skin: per-vertex colours for a PLY viewer.

#include "evaluation/face_region.h"
#include "mesh/triangle_mesh.h"
#include "raycast/ray_scene.h"

namespace likeness::evaluation {

struct HeatmapOptions {
    double clampMm = 5.0;                        // |signed distance| at which the colour saturates, > 0
    mesh::Rgb8 outsideRegion = {128, 128, 128};  // vertices outside the face region
};

// Diverging colour of a signed distance (mm): white at 0, towards pure red (255,0,0) for the reconstruction
// outside the truth, pure blue (0,0,255) for inside, linear in |d| / clampMm and saturated beyond.
mesh::Rgb8 heatmapColor(double signedMm, double clampMm = 5.0);

// A copy of `truth` whose vertex colours show the signed distance from each vertex to `reconstruction`
// (positive where the reconstruction lies outside, along the truth's area-weighted vertex normal); grey
// outside `region` when one is given. Batched closest-point queries, O(V log F).
mesh::TriangleMesh heatmapMesh(const mesh::TriangleMesh& truth, const raycast::RayScene& reconstruction,
                               const FaceRegion* region, const HeatmapOptions& options = {});

}  // namespace likeness::evaluation

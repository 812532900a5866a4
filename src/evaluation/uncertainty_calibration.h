#pragma once
// Is a face's predicted uncertainty honest? For every face vertex inside the region (all without one), the
// distance from the vertex to the true skin against the vertex's predicted standard deviation: a
// calibrated prediction has 68.3 % of the vertices within one SD and 95.4 % within two. Also the
// predicted SD's mean and 95th percentile per sub-region (the report's summary).

#include <string>
#include <vector>

#include "evaluation/face_region.h"
#include "mesh/triangle_mesh.h"
#include "raycast/ray_scene.h"

namespace likeness::evaluation {

struct SdSummary {
    std::string region;  // "face" (or "all"), then each sub-region with vertices
    int vertices = 0;
    double meanMm = 0.0, p95Mm = 0.0;
};

struct Calibration {
    int vertices = 0;
    double within1Sd = 0.0, within2Sd = 0.0;  // shares
    double meanSdMm = 0.0, meanErrorMm = 0.0;  // mean predicted SD, mean |distance to the truth|
    // The SD s0 that, added in quadrature to every vertex's, would put 68.3 % within one SD (0 when the
    // prediction already covers that much): what the prediction leaves out.
    double missingSdMm = 0.0;
};

// Mean and p95 of `sd` (one per vertex of `face`) over the region and each sub-region. Throws Error when the
// counts differ.
std::vector<SdSummary> summariseSd(const mesh::TriangleMesh& face, const std::vector<float>& sd,
                                   const FaceRegion* region);

// Distances by closest point on `truth`. Throws Error when the counts differ or no vertex is in the region.
Calibration calibrate(const mesh::TriangleMesh& face, const std::vector<float>& sd, const raycast::RayScene& truth,
                      const FaceRegion* region);

}  // namespace likeness::evaluation

#pragma once
// Accuracy of a reconstructed face against the true skin surface (`likeness eval`): distances in both
// directions over the face region (or the whole surfaces), area-weighted.
//
//   truth -> reconstruction  samples of the truth (inside the region) to the reconstruction: does the face
//                            cover the true skin?
//   reconstruction -> truth  samples of the reconstruction (inside the region) to the truth: does it add
//                            surfaces that are not skin (sheets inside the head, skull showing through)?
//
// By default only what one sees of each surface counts (outer_surface.h): surfaces inside the head that the
// true mesh carries (inner lips, oral cavity, airways) or a reconstruction carries (a skull offset keeps its
// orbits, nasal cavity and teeth) are left out of both directions.
//
// Signs follow the truth normal in both directions: positive where the reconstruction lies outside the true
// skin. The headline figure is the symmetric mean, the average of the two directions' mean absolute distances.

#include <optional>
#include <string>
#include <vector>

#include "core/json_file.h"
#include "evaluation/distance_statistics.h"
#include "evaluation/face_region.h"
#include "evaluation/outer_surface.h"
#include "evaluation/surface_distance.h"
#include "mesh/triangle_mesh.h"

namespace likeness::evaluation {

struct EvaluationOptions {
    SurfaceSampleOptions sampling;            // both surfaces are sampled this densely (default 1 mm)
    std::string truthName = "truth surface";  // names used in error messages (e.g. the file paths)
    std::string reconstructionName = "reconstruction";
    bool outerSurfacesOnly = true;  // compare the outer surfaces only (what one sees of either)
    OuterSurfaceOptions outer;
};

// The figures of one region.
struct RegionEvaluation {
    std::string name;  // "face", "all", or a sub-region name ("forehead", ...)
    DistanceStatistics truthToReconstruction;
    DistanceStatistics reconstructionToTruth;
    double symmetricMean = 0.0;  // (mean |d| truth -> recon + mean |d| recon -> truth) / 2, mm
};

struct Evaluation {
    bool faceRegion = false;                       // false: the whole surfaces were compared
    std::vector<RegionEvaluation> regions;         // [0] "face" or "all"; then each sub-region sampled on both sides
    std::optional<OuterSurfaceReport> truthOuter;  // with outerSurfacesOnly: how much of each is outer
    std::optional<OuterSurfaceReport> reconstructionOuter;
};

// Evaluates `reconstruction` against `truth`. With a region, each surface is restricted to it (the truth's
// samples for truth -> recon, the reconstruction's for recon -> truth) and sub-regions get their own rows;
// without one the whole surfaces are compared. Throws Error naming the surface when a mesh has no triangles
// or no part of it lies in the region.
Evaluation evaluateReconstruction(const mesh::TriangleMesh& reconstruction, const mesh::TriangleMesh& truth,
                                  const FaceRegion* region, const EvaluationOptions& options = {});

// Machine-readable form: {"region": "face"|"all", "regions": [{"name", "symmetric_mean_mm",
// "truth_to_reconstruction": {...}, "reconstruction_to_truth": {...}}]} with the statistics in mm, mm² and shares.
Json evaluationToJson(const Evaluation& evaluation);

}  // namespace likeness::evaluation

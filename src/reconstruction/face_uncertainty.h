#pragma once
// A case's faces' uncertainty, written with each face: the predicted SD of the H-spline's statistical prior
// (vertex scalar "sd_mm", methods::MethodFace::sdMm) and, beside it, the spread across the variants
// ("variant_spread_mm": per vertex, the range of the variants' positions along the first face's normal; the
// H-spline's faces share one tessellation, so vertex i is the same (u,v) on every face). Summarised per face
// sub-region (mean and p95) for the report.

#include <vector>

#include "core/json_file.h"
#include "forensic/dowel.h"
#include "methods/reconstruction_method.h"

namespace likeness::reconstruction {

// Adds the scalars to every face's mesh (the spread only when there are two faces or more of one vertex count).
void attachUncertainty(std::vector<methods::MethodFace>& faces);

// {"sd_mm": [{"region", "vertices", "mean", "p95"}...], "variant_spread_mm": [...]} for the scalars `face`
// carries, over the face region of `dowels` (the whole face when the dowels do not name its landmarks).
Json uncertaintySummary(const methods::MethodFace& face, const std::vector<forensic::Dowel>& dowels);

}  // namespace likeness::reconstruction

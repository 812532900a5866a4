#pragma once
// Placing the generic head around the skull: a similarity (optionally per-axis scale) from the
// template's frame to skull coordinates, by least squares on the named dowel tips against the template's
// landmark points, refined by closest-point iterations on every tip.

#include <map>
#include <string>
#include <vector>

#include "core/similarity_fit.h"
#include "spline/hierarchical_surface.h"

namespace likeness::methods {

struct AlignmentOptions {
    bool anisotropic = false;  // per-axis scale of the template (head breadth, height, depth)
    int closestPointIterations = 20;
    double convergenceMm = 1e-3;  // stop when no template point moves more than this between iterations
    int tessellation = 96;        // samples around and up the template for the closest-point stage
    double namedWeight = 4.0;     // weight of a named tip's landmark pair against a closest-point pair
};

struct AlignmentResult {
    Similarity transform;  // template frame -> skull coordinates
    int namedPairs = 0;
    int iterations = 0;
    double rmsNamedMm = 0;  // named tips to their transformed template landmarks
    double rmsAllMm = 0;    // every tip to the transformed template surface (closest point)
};

// `tips` in skull coordinates; `names[i]` empty for an unnamed tip. Needs three named tips whose names
// `landmarkUv` knows, not collinear; throws Error otherwise (listing the names it could use).
AlignmentResult alignTemplate(const spline::HierarchicalSurface& head, const std::map<std::string, Vec2>& landmarkUv,
                              const std::vector<Vec3>& tips, const std::vector<std::string>& names,
                              const AlignmentOptions& options = {});

// Inverse of a similarity: skull coordinates -> template frame.
Vec3 inverseApply(const Similarity& transform, const Vec3& y);

}  // namespace likeness::methods

#pragma once
// Intermediate dowels between the standard ones (seed 000, section IV.A–C, methods/network_subdivision.h):
// every triangle of the landmark network is subdivided regularly; each new point is projected onto the
// skull (inside a triangle along its normal, on an edge along the sum of the two triangles' normals, eq. 2)
// and kept only when the skull lies within a distance threshold (so no dowel stands over missing bone or
// inside an orbit); its depth and direction are blended from its corner dowels' (eq. 4–12) at that point.

#include <array>
#include <vector>

#include "forensic/dowel.h"
#include "forensic/skull_model.h"

namespace likeness::methods {

struct ExtraDowelOptions {
    int segments = 4;              // each network edge is cut into this many pieces (seed 000's LOD + 1)
    double maxProjectionMm = 6.0;  // d_max, both ways along the axis: farther skull hits are dropped
    double maxTurnDeg = 60.0;      // drop a point whose skull normal turns more than this from the blended direction
    double normalRadiusMm = 5.0;   // for that check
};

// An extra dowel and how it blends its corners: depth = Σ weight_k · depth(from_k) for whatever depth
// set is current, so variants need no new projection.
struct ExtraDowel {
    forensic::Dowel dowel;      // name empty, set "extra", no depth
    std::array<int, 3> from{};  // indices into the standard dowels (unused corners have weight 0)
    std::array<double, 3> weights{};
};

struct ExtraDowelReport {
    int candidates = 0;
    int droppedNoBone = 0;  // no skull within maxProjectionMm along the projection line
    int droppedTurned = 0;  // skull found, but facing away from the blended direction
};

// `standard`: placed dowels (positions on the skull, directions set). `triangles`: the network over them.
std::vector<ExtraDowel> generateExtraDowels(const forensic::SkullModel& skull,
                                            const std::vector<forensic::Dowel>& standard,
                                            const std::vector<std::array<int, 3>>& triangles,
                                            const ExtraDowelOptions& options, ExtraDowelReport* report = nullptr);

// Depth of an extra dowel from its corners' depths.
double blendedDepth(const ExtraDowel& extra, const std::vector<double>& standardDepths);

}  // namespace likeness::methods

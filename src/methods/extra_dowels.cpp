// Seed 000, "Computerized Three-Dimensional Craniofacial Reconstruction from Skulls Based on Landmarks",
// IV.A–C (methods/network_subdivision.h, shared with the template-free method): the network over the
// standard dowels subdivided regularly, each new point projected onto the skull within d_max, and its
// depth and direction blended from its corners by areas (eq. 4–8) or distances (eq. 9–12) at the bone
// point it met. A point that meets no bone within d_max is no dowel; nor is one whose bone faces away from
// its blended direction (the fit would fold the skin there).
#include "methods/extra_dowels.h"

#include <cmath>

#include "methods/network_subdivision.h"

namespace likeness::methods {

std::vector<ExtraDowel> generateExtraDowels(const forensic::SkullModel& skull,
                                            const std::vector<forensic::Dowel>& standard,
                                            const std::vector<std::array<int, 3>>& triangles,
                                            const ExtraDowelOptions& options, ExtraDowelReport* report) {
    const NetworkSubdivision net(standard, triangles, options.segments);
    const std::vector<NetworkPoint>& points = net.points();
    const std::size_t first = static_cast<std::size_t>(net.landmarkCount());  // the standard dowels themselves
    const std::vector<NetworkHit> hits =
        projectNetworkPoints(skull, points, first, options.maxProjectionMm, options.maxProjectionMm);
    ExtraDowelReport counts;
    counts.candidates = static_cast<int>(points.size() - first);
    std::vector<ExtraDowel> out;
    for (std::size_t i = first; i < points.size(); ++i) {
        if (!hits[i].accepted) {
            ++counts.droppedNoBone;
            continue;
        }
        const std::array<double, 3> weights = blendWeights(points[i], hits[i].point, standard);
        const Vec3 direction = blendedDirection(points[i], weights, standard);
        const Vec3 skullNormal = skull.stableNormal(hits[i].point, options.normalRadiusMm);
        if (skullNormal.dot(direction) < std::cos(options.maxTurnDeg * M_PI / 180.0)) {
            ++counts.droppedTurned;
            continue;
        }
        ExtraDowel x;
        x.dowel.position = hits[i].point;
        x.dowel.direction = direction;
        x.dowel.hasDirection = true;
        x.dowel.set = "extra";
        x.from = points[i].from;
        x.weights = weights;
        out.push_back(x);
    }
    if (report) *report = counts;
    return out;
}

double blendedDepth(const ExtraDowel& extra, const std::vector<double>& standardDepths) {
    double depth = 0;
    for (int k = 0; k < 3; ++k) depth += extra.weights[k] * standardDepths[extra.from[k]];
    return depth;
}

}  // namespace likeness::methods

#include "forensic/dowel_placement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace likeness::forensic {
namespace {

std::string label(const DowelSet& set, std::size_t i) {
    return set.dowels[i].name.empty() ? "dowel " + std::to_string(i) : set.dowels[i].name;
}

std::string format(const char* fmt, double x) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, fmt, x);
    return buffer;
}

}  // namespace

PlacementReport placeDowels(const SkullModel& skull, DowelSet& set, const PlacementOptions& options) {
    PlacementReport report;
    for (std::size_t i = 0; i < set.dowels.size(); ++i) {
        Dowel& d = set.dowels[i];
        const raycast::ClosestPoint c = skull.scene().closestPoint(d.position);
        if (c.distance > options.maxSnapMm)
            throw Error((options.context.empty() ? "" : options.context + ": ") + label(set, i) + " lies " +
                        format("%.1f", c.distance) + " mm from the skull (more than " +
                        format("%.1f", options.maxSnapMm) + " mm): it misses the skull");
        report.snapDistanceMm.push_back(c.distance);
        d.position = c.point;
        if (!d.hasDirection) {
            d.direction = skull.stableNormal(d.position, options.normalRadiusMm);
            d.hasDirection = true;
        }
    }
    report.issues = validateDowels(skull, set, options);
    return report;
}

std::vector<PlacementIssue> validateDowels(const SkullModel& skull, const DowelSet& set,
                                           const PlacementOptions& options) {
    std::vector<PlacementIssue> issues;
    for (std::size_t i = 0; i < set.dowels.size(); ++i) {
        const Dowel& d = set.dowels[i];
        const Vec3 normal = skull.stableNormal(d.position, options.normalRadiusMm);
        const double angle = std::acos(std::clamp(normal.dot(d.direction), -1.0, 1.0)) * 180.0 / M_PI;
        if (angle > 90.0)
            issues.push_back({i, label(set, i) + ": direction points into the skull (" + format("%.0f", angle) +
                                     "° from the skull normal)"});
        if (!d.depthMm) continue;
        raycast::Ray ray;
        ray.direction = d.direction;
        ray.origin = d.position + 0.05 * d.direction;  // step off the bone the base stands on
        ray.tFar = std::max(0.0, *d.depthMm - 0.05);
        const raycast::Hit hit = skull.scene().intersect(ray);
        if (hit.hit)
            issues.push_back({i, label(set, i) + ": the dowel passes through bone " +
                                     format("%.1f", hit.distance + 0.05) + " mm from its base"});
        if (skull.closed() && skull.scene().isInside(d.tip()))
            issues.push_back({i, label(set, i) + ": the tip lies inside the skull"});
    }
    return issues;
}

}  // namespace likeness::forensic

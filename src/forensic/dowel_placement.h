#pragma once
// Standing dowels on the skull: each base is snapped to the closest point of the skull, a missing
// direction becomes the stable skull normal there, and the result is checked (a dowel pointing into the
// skull, a stick passing through bone, a tip inside the skull).

#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "forensic/skull_model.h"

namespace likeness::forensic {

struct PlacementOptions {
    double normalRadiusMm = 5.0;  // radius of the area-weighted normal (SkullModel::stableNormal)
    double maxSnapMm = 5.0;       // a base farther than this from the skull is an error (it misses the skull)
    std::string context;          // names the dowel file in errors
};

struct PlacementIssue {
    std::size_t dowel = 0;
    std::string message;  // e.g. "nasion: direction points into the skull (103° from the skull normal)"
};

struct PlacementReport {
    std::vector<double> snapDistanceMm;  // per dowel, how far its base moved
    std::vector<PlacementIssue> issues;  // validation findings; the dowels are still placed
};

// Snaps and orients `dowels` in place; validates tips for dowels with a depth. Throws Error (naming the
// dowel and options.context) for a base farther than maxSnapMm from the skull.
PlacementReport placeDowels(const SkullModel& skull, DowelSet& dowels, const PlacementOptions& options = {});

// The validation part alone, for dowels already placed (after depths were assigned).
std::vector<PlacementIssue> validateDowels(const SkullModel& skull, const DowelSet& dowels,
                                           const PlacementOptions& options = {});

}  // namespace likeness::forensic

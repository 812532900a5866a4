#pragma once
// The landmarks of a dowel set's catalogue that have no dowel: what an incomplete skull (no mandible, no
// nasal bones) left out of the placement, for the reconstruction report and the log.

#include <string>
#include <vector>

#include "forensic/dowel.h"

namespace likeness::reconstruction {

// The entries of catalogue `dowels.landmarkSet` (assets/landmarks/<name>.json) without a dowel of that name, in
// the catalogue's order; empty when the set names no catalogue or none of that name is shipped.
std::vector<std::string> missingLandmarks(const forensic::DowelSet& dowels);

// "no dowel for 8 of rhine's 32 landmarks: lower-lip-margin, ..." and what `method` does there; empty when none.
std::string missingLandmarksSummary(const std::vector<std::string>& missing, const forensic::DowelSet& dowels,
                                    const std::string& method);

}  // namespace likeness::reconstruction

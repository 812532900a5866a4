#pragma once
// Depths for a list of landmarks from a chosen table. A landmark the table lacks (damaged cell,
// absent column, unknown row) is an error listing every such landmark, unless the caller chose a
// fill policy: then the depth comes from the nearest related table and the fill is recorded.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "forensic/landmark_catalogue.h"
#include "forensic/tissue_depth_library.h"

namespace likeness::forensic {

// Where a missing depth may be taken from. Only tables of the same set, population and sex qualify.
//  NearestBuild:    same age group, another build, nearest first: from normal try obese then
//                   emaciated; from emaciated normal then obese; from obese normal then emaciated.
//  NearestAgeGroup: same build, another age group, by distance between the groups' mid-ages
//                   ("19-34" -> 26.5, "60+" -> 65); on a tie the younger group first.
enum class FillPolicy { None, NearestBuild, NearestAgeGroup };

// "none", "nearest-build", "nearest-age-group".
std::string_view fillPolicyName(FillPolicy policy);
// Inverse of fillPolicyName; throws Error listing the valid names.
FillPolicy parseFillPolicy(std::string_view name);

struct DepthLookupOptions {
    FillPolicy fill = FillPolicy::None;            // default: a missing depth is an error
    const LandmarkCatalogue* catalogue = nullptr;  // when set, names of its entries ("gonion-l") map to their table row
};

// One looked-up depth.
struct LandmarkDepth {
    std::string landmark;  // as asked for
    std::string row;       // table row key it was read from
    double depthMm = 0;    //
    std::optional<int> n;  // sample size of the cell it came from
    std::string tableId;   // table it came from (the chosen one unless filled)
};

// One depth taken from another table because the chosen one lacks it.
struct DepthFill {
    std::string landmark;     // as asked for
    std::string fromTableId;  // where the depth came from
    double depthMm = 0;       //
    std::string reason;       // why the chosen table lacks it
};

// The result: depths in the order asked for, and every fill.
struct DepthLookup {
    std::string tableId;
    FillPolicy fill = FillPolicy::None;
    std::vector<LandmarkDepth> depths;
    std::vector<DepthFill> fills;
};

// Looks up `landmarks` in table `tableId`. Throws Error for an unknown id (see resolve) and, when a
// depth is missing and no fill policy supplies one, Error "<id>: no depth for K of M landmarks:
// name (reason), ...", naming every missing landmark.
DepthLookup lookupDepths(const TissueDepthLibrary& library, std::string_view tableId,
                         const std::vector<std::string>& landmarks, const DepthLookupOptions& options = {});

// The tables a policy draws from for `table`, nearest first (empty for FillPolicy::None).
std::vector<const TissueDepthTable*> fillCandidates(const TissueDepthLibrary& library, const TissueDepthTable& table,
                                                    FillPolicy policy);

}  // namespace likeness::forensic

#pragma once
// A virtual dowel (seed 002, "Facial Reconstruction"): a tissue-depth marker standing on the skull.
// Tip = base + depth × direction; the face is fitted through the tips, normal to the dowels.

#include <optional>
#include <string>
#include <vector>

#include "core/types.h"

namespace likeness::forensic {

// Plausibility bounds where dowels enter (files, the studio): the deepest soft tissue in the depth tables
// is about 40 mm (obese submental), so 100 mm leaves room for any real case and refuses typing mistakes;
// a skull is a few hundred mm across; a case has tens of dowels, with the extra and vault ones hundreds.
constexpr double kMaxDepthMm = 100.0;
constexpr double kMaxCoordinateMm = 1e5;
constexpr std::size_t kMaxDowels = 10000;

struct Dowel {
    std::string name;                // landmark name from the catalogue, or empty for an extra dowel
    Vec3 position = Vec3::Zero();    // base on the skull, mm, skull coordinates
    Vec3 direction = Vec3::UnitZ();  // unit, out of the skull
    bool hasDirection = false;       // false: the default (stable skull normal) is to be computed
    std::optional<double> depthMm;   // empty: looked up in the chosen table by name
    std::optional<Vec2> uv;          // the head parameter the dowel pulls, when given
    std::string set = "standard";    // data set; fit plans bind data sets to levels

    // Precondition: depthMm is set.
    Vec3 tip() const { return position + *depthMm * direction; }
};

struct DowelSet {
    std::string landmarkSet;  // catalogue the names come from (e.g. "rhine"), may be empty
    std::vector<Dowel> dowels;

    // The dowel named `name`, or nullptr.
    const Dowel* find(const std::string& name) const;
};

}  // namespace likeness::forensic

#pragma once
// The part of a dowel file (`"format": "likeness-dowels/1"`) that `likeness eval` needs: names,
// positions on the skull, directions and depths. A local reader until the shared dowel reader replaces it.

#include <optional>
#include <string>
#include <vector>

#include "core/types.h"

namespace likeness::cli {

struct EvalDowel {
    std::string name;               // empty for an unnamed dowel
    Vec3 position = Vec3::Zero();   // skull coordinates, mm
    std::optional<double> depth;    // "depth_mm", >= 0, when the file gives it
    std::optional<Vec3> direction;  // "direction", made unit, when the file gives it
};

// Reads the dowels of `path`. Throws Error naming the file and the field for unreadable JSON, a wrong
// format or units, a dowel without a valid position, a zero or non-finite direction, and a negative or
// non-numeric depth.
std::vector<EvalDowel> readEvalDowels(const std::string& path);

}  // namespace likeness::cli

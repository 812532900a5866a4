#pragma once
// The dowel file, "format": "likeness-dowels/1" (docs/formats.md): units mm, skull coordinates,
// {"format", "units", "landmark_set", "dowels": [{"name", "position", "direction"?, "depth_mm"?, "uv"?,
// "set"?}]}. A missing direction means the skull normal; a missing depth, the chosen table's value.

#include <string>

#include "core/json_file.h"
#include "forensic/dowel.h"

namespace likeness::forensic {

// Reads and checks a dowel file: throws Error naming the file, the dowel (index and name) and the field
// for a wrong format, units other than mm, non-finite or zero-length vectors, negative depths, duplicate
// names, or an empty list.
DowelSet readDowelFile(const std::string& path);

// One entry of the "dowels" list (also used by the studio's project file). Errors name `context` (and the
// dowel's name when it has one) and the field.
Dowel dowelFromJson(const Json& entry, const std::string& context);
// The entry for `dowel`: direction, depth and (u,v) only where known, "set" only when not "standard".
Json dowelToJson(const Dowel& dowel);

// Writes a dowel file atomically (directions and depths only where known).
void writeDowelFile(const std::string& path, const DowelSet& dowels);

}  // namespace likeness::forensic

#pragma once
// The numbered-slice file lists of NRRD ("data file: CThead.%d 1 113 1") and MetaImage
// ("ElementDataFile = slice%03d.raw 1 40 1"): a printf-style pattern with one %d conversion.

#include <string>
#include <vector>

namespace likeness::volume {

// File names for pattern with numbers min, min+step, ... while <= max (>= max for a negative step).
// The pattern must hold exactly one %d (optionally %0<width>d or %<width>d); %% is a literal '%'.
// Throws Error naming `file` for a bad pattern, a zero step or a step running away from max.
std::vector<std::string> expandSliceFilePattern(const std::string& pattern, long long min, long long max,
                                                long long step, const std::string& file);

}  // namespace likeness::volume

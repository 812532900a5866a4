#pragma once
// The numbered-slice file lists of NRRD ("data file: CThead.%d 1 113 1") and MetaImage
// ("ElementDataFile = slice%03d.raw 1 40 1"): a printf-style pattern with one %d conversion.

#include <cstddef>
#include <string>
#include <vector>

namespace likeness::volume {

// The most numbered slice files a header may name (a CT has a few thousand slices at most).
inline constexpr std::size_t kMaxSliceFiles = 100000;

// How many numbers min, min+step, ... up to max hold, computed without building the list. Throws Error
// naming `file` for a zero step, a step running away from max, or more than kMaxSliceFiles numbers.
std::size_t sliceFileCount(long long min, long long max, long long step, const std::string& file);

// File names for pattern with numbers min, min+step, ... while <= max (>= max for a negative step).
// The pattern must hold exactly one %d (optionally %0<width>d or %<width>d); %% is a literal '%'.
// Throws Error naming `file` for a bad pattern and everything sliceFileCount throws.
std::vector<std::string> expandSliceFilePattern(const std::string& pattern, long long min, long long max,
                                                long long step, const std::string& file);

}  // namespace likeness::volume

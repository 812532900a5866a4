#pragma once
// Where the shared assets (landmark catalogues, tissue-depth tables) are found at run time.

#include <string>

namespace likeness::forensic {

// The assets directory, the first that exists of: $LIKENESS_ASSETS (when set, it must exist);
// the source tree's assets/ (compiled in as LIKENESS_SOURCE_ASSETS_DIR); <exe>/../share/likeness/assets.
// Throws Error listing the places tried when none exists.
std::string assetsDirectory();

}  // namespace likeness::forensic

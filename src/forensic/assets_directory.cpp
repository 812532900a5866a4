#include "forensic/assets_directory.h"

#include "core/resource_directory.h"

namespace likeness::forensic {

std::string assetsDirectory() {
#ifdef LIKENESS_SOURCE_ASSETS_DIR
    return resourceDirectory("LIKENESS_ASSETS", LIKENESS_SOURCE_ASSETS_DIR, "assets");
#else
    return resourceDirectory("LIKENESS_ASSETS", "", "assets");
#endif
}

}  // namespace likeness::forensic

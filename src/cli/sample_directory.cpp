#include "cli/sample_directory.h"

#include <cstdlib>

namespace likeness::cli {

std::string sampleDirectory() {
    if (const char* env = std::getenv("LIKENESS_SAMPLE_DIR"); env && *env) return env;
    return LIKENESS_DEFAULT_SAMPLE_DIR;
}

}  // namespace likeness::cli

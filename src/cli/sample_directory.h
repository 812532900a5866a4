#pragma once
// The sample case tools/setup.sh prepares (tools/prepare_sample.sh), which subcommands use by default.

#include <string>

namespace likeness::cli {

// LIKENESS_SAMPLE_DIR when set, else the build tree's sample folder.
std::string sampleDirectory();

}  // namespace likeness::cli

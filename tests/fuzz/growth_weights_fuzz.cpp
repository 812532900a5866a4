// libFuzzer target for growth::readGrowthWeights (growth weights JSON).
// Any input must give a result or throw likeness::Error; anything else (a crash, a sanitizer report,
// another exception, an allocation past -rss_limit_mb) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "growth/growth_weights_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return likeness::fuzz::readFile("growth-weights.json", data, size,
                                    [](const std::string& path) { (void)likeness::growth::readGrowthWeights(path); });
}

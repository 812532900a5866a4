// libFuzzer target for a MetaImage file with its data attached (.mha) through volume::readVolume.
// Any input must give a result or throw likeness::Error; anything else (a crash, a sanitizer report,
// another exception, an allocation past -rss_limit_mb) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "volume/read_volume.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return likeness::fuzz::readFile("volume.mha", data, size,
                                    [](const std::string& path) { (void)likeness::volume::readVolume(path); });
}

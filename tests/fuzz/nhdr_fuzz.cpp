// libFuzzer target for a detached NRRD header (.nhdr) and its data file through volume::readVolume; the input is
// "<header>\n--data--\n<data>" (fuzz_input.h), the seeds' headers name "data file: volume.raw".
// Any input must give a result or throw likeness::Error; anything else (a crash, a sanitizer report,
// another exception, an allocation past -rss_limit_mb) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "volume/read_volume.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = likeness::fuzz::writeDetached("volume.nhdr", data, size);
    try {
        (void)likeness::volume::readVolume(path);
    } catch (const likeness::Error&) {
    }
    return 0;
}

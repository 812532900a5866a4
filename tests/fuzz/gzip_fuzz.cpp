// libFuzzer target for volume::inflateGzip (gzip/zlib data of compressed NRRD, MetaImage and .inr.gz).
// The first four input bytes are the expected range: bytes 0-1 (little-endian) the count of bytes
// wanted (up to 65535), bytes 2-3 the bytes skipped; the rest is the compressed stream. The result
// must hold exactly the count asked for, or the call throws likeness::Error; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "core/error.h"
#include "volume/gzip_decompress.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 4) return 0;
    const std::size_t count = data[0] | (std::size_t{data[1]} << 8);
    const std::size_t skip = data[2] | (std::size_t{data[3]} << 8);
    std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 4, size - 4));
    try {
        const std::string bytes = likeness::volume::inflateGzip(in, skip, count, "fuzz.gz");
        if (bytes.size() != count) std::abort();
    } catch (const likeness::Error&) {
    }
    return 0;
}

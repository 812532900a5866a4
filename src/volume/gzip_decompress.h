#pragma once
// gzip/zlib decompression for compressed NRRD, MetaImage and .inr.gz data, through zlib when the
// build found it (LIKENESS_VOLUME_ZLIB); without zlib every call throws "unsupported encoding".

#include <string>

namespace likeness::volume {

// True when this build can decompress.
bool gzipAvailable();

// Inflates a gzip or zlib stream (detected from its header). Throws Error naming `file` for corrupt
// or truncated data, or when built without zlib.
std::string decompressGzip(const std::string& compressed, const std::string& file);

}  // namespace likeness::volume

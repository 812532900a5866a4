#pragma once
// gzip/zlib decompression for compressed NRRD, MetaImage and .inr.gz data, through zlib when the
// build found it (LIKENESS_VOLUME_ZLIB); without zlib every read throws "unsupported encoding".
// A stream is inflated only as far as the caller asks: a small file inflating to gigabytes costs
// only the bytes the header needs.

#include <cstddef>
#include <istream>
#include <memory>
#include <string>

namespace likeness::volume {

// True when this build can decompress.
bool gzipAvailable();

// Inflates a gzip or zlib stream (detected from its header) read from `in`, on demand.
class GzipInflater {
  public:
    // Reads compressed bytes from `in` (which must outlive the inflater); `file` names errors.
    GzipInflater(std::istream& in, std::string file);
    ~GzipInflater();
    GzipInflater(const GzipInflater&) = delete;
    GzipInflater& operator=(const GzipInflater&) = delete;

    // Up to `n` decompressed bytes into `out`; fewer only at the end of the stream. Throws Error naming
    // the file for corrupt data or a stream cut short (no gzip end marker).
    std::size_t read(char* out, std::size_t n);
    // True when the stream holds no further decompressed byte (may inflate one byte to find out).
    bool atEnd();

  private:
    struct State;
    std::unique_ptr<State> state_;
};

// Decompressed bytes [skip, skip + count) of the stream in `in`, inflating no further (memory grows
// with the bytes really produced). Throws Error naming `file` when the stream holds fewer; warns when
// it holds more (the rest is ignored).
std::string inflateGzip(std::istream& in, std::size_t skip, std::size_t count, const std::string& file);

}  // namespace likeness::volume

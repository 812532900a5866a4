#include "volume/gzip_decompress.h"

#include "core/error.h"

#ifdef LIKENESS_VOLUME_ZLIB
#include <zlib.h>
#endif

namespace likeness::volume {

#ifdef LIKENESS_VOLUME_ZLIB

bool gzipAvailable() {
    return true;
}

std::string decompressGzip(const std::string& compressed, const std::string& file) {
    z_stream zs{};
    if (inflateInit2(&zs, 15 + 32) != Z_OK) throwFileError(file, "cannot initialise zlib");  // 32: gzip or zlib
    std::string out;
    out.resize(compressed.size() * 4 + 1024);
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
    zs.avail_in = static_cast<uInt>(compressed.size());
    int rc = Z_OK;
    while (rc != Z_STREAM_END) {
        if (zs.total_out >= out.size()) out.resize(out.size() * 2);
        zs.next_out = reinterpret_cast<Bytef*>(out.data() + zs.total_out);
        zs.avail_out = static_cast<uInt>(out.size() - zs.total_out);
        rc = inflate(&zs, Z_NO_FLUSH);
        if (rc == Z_BUF_ERROR && zs.avail_in == 0) break;
        if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) break;
    }
    const std::size_t produced = zs.total_out;
    inflateEnd(&zs);
    if (rc != Z_STREAM_END)
        throwFileError(file, std::string("gzip data is ") + (rc == Z_BUF_ERROR ? "truncated" : "corrupt"));
    out.resize(produced);
    return out;
}

#else

bool gzipAvailable() {
    return false;
}

std::string decompressGzip(const std::string&, const std::string& file) {
    throwFileError(file, "unsupported encoding gzip (this build has no zlib)");
}

#endif

}  // namespace likeness::volume

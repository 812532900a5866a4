#include "volume/gzip_decompress.h"

#include <algorithm>
#include <vector>

#include "core/error.h"
#include "core/log.h"

#ifdef LIKENESS_VOLUME_ZLIB
#include <zlib.h>
#endif

namespace likeness::volume {
namespace {

constexpr std::size_t kChunk = std::size_t(1) << 16;   // compressed bytes read at a time
constexpr std::size_t kGrowth = std::size_t(1) << 24;  // decompressed bytes added at a time

}  // namespace

#ifdef LIKENESS_VOLUME_ZLIB

struct GzipInflater::State {
    std::istream& in;
    std::string file;
    z_stream zs{};
    std::vector<char> input = std::vector<char>(kChunk);
    bool ended = false;
    char lookahead = 0;
    bool haveLookahead = false;
    State(std::istream& s, std::string f) : in(s), file(std::move(f)) {}
};

bool gzipAvailable() {
    return true;
}

GzipInflater::GzipInflater(std::istream& in, std::string file) : state_(std::make_unique<State>(in, std::move(file))) {
    if (inflateInit2(&state_->zs, 15 + 32) != Z_OK)  // 32: gzip or zlib header
        throwFileError(state_->file, "cannot initialise zlib");
}

GzipInflater::~GzipInflater() {
    inflateEnd(&state_->zs);
}

std::size_t GzipInflater::read(char* out, std::size_t n) {
    State& s = *state_;
    std::size_t produced = 0;
    if (s.haveLookahead && n > 0) {
        out[produced++] = s.lookahead;
        s.haveLookahead = false;
    }
    while (produced < n && !s.ended) {
        if (s.zs.avail_in == 0) {
            s.in.read(s.input.data(), static_cast<std::streamsize>(s.input.size()));
            s.zs.next_in = reinterpret_cast<Bytef*>(s.input.data());
            s.zs.avail_in = static_cast<uInt>(s.in.gcount());
            if (s.zs.avail_in == 0) throwFileError(s.file, "gzip data is truncated");
        }
        const std::size_t room = std::min<std::size_t>(n - produced, 1u << 30);
        s.zs.next_out = reinterpret_cast<Bytef*>(out + produced);
        s.zs.avail_out = static_cast<uInt>(room);
        const int rc = inflate(&s.zs, Z_NO_FLUSH);
        produced += room - s.zs.avail_out;
        if (rc == Z_STREAM_END)
            s.ended = true;
        else if (rc != Z_OK && rc != Z_BUF_ERROR)
            throwFileError(s.file, "gzip data is corrupt");
    }
    return produced;
}

bool GzipInflater::atEnd() {
    State& s = *state_;
    if (s.haveLookahead) return false;
    char c = 0;
    if (read(&c, 1) == 0) return true;
    s.lookahead = c;
    s.haveLookahead = true;
    return false;
}

#else

struct GzipInflater::State {};

bool gzipAvailable() {
    return false;
}

GzipInflater::GzipInflater(std::istream&, std::string file) {
    throwFileError(file, "unsupported encoding gzip (this build has no zlib)");
}

GzipInflater::~GzipInflater() = default;

std::size_t GzipInflater::read(char*, std::size_t) {
    return 0;
}

bool GzipInflater::atEnd() {
    return true;
}

#endif

std::string inflateGzip(std::istream& in, std::size_t skip, std::size_t count, const std::string& file) {
    GzipInflater inflater(in, file);
    std::string out;
    std::size_t skipped = 0;
    while (skipped < skip) {  // skipped bytes pass through a small buffer, never kept
        char scratch[kChunk];
        const std::size_t got = inflater.read(scratch, std::min(kChunk, skip - skipped));
        if (got == 0)
            throwFileError(file, "gzip data holds " + std::to_string(skipped) + " bytes, fewer than the " +
                                     std::to_string(skip) + " bytes to skip");
        skipped += got;
    }
    while (out.size() < count) {
        const std::size_t before = out.size();
        out.resize(before + std::min(kGrowth, count - before));
        const std::size_t got = inflater.read(out.data() + before, out.size() - before);
        out.resize(before + got);
        if (got == 0)
            throwFileError(file, "truncated voxel data: gzip data holds " + std::to_string(skip + before) + " bytes, " +
                                     std::to_string(skip + count) + " needed");
    }
    if (!inflater.atEnd())
        logWarning(file + ": gzip data holds more than the " + std::to_string(skip + count) +
                   " bytes the header declares; the rest is ignored");
    return out;
}

}  // namespace likeness::volume

#include "volume/voxel_data_file.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "core/error.h"
#include "core/log.h"
#include "volume/gzip_decompress.h"
#include "volume/header_fields.h"

namespace likeness::volume::detail {
namespace {

constexpr std::size_t kReadChunk = std::size_t(1) << 24;      // bytes read (and allocated) at a time
constexpr std::size_t kMaxStreamSkip = std::size_t(1) << 30;  // byte skip allowed on a device or pipe

// The size of a regular file; nothing for devices, pipes and sockets (whose size says nothing).
std::optional<std::size_t> regularFileSize(const std::string& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
    const auto size = std::filesystem::file_size(file, ec);
    if (ec) return std::nullopt;
    return static_cast<std::size_t>(size);
}

// Skips `n` bytes at the current position; `pos` is the position before, advanced by n.
void skipBytes(std::ifstream& in, std::size_t n, std::size_t& pos, const std::optional<std::size_t>& size,
               const std::string& file, const char* what) {
    if (size) {
        if (n > *size - std::min(pos, *size))
            throwFileError(file, std::string(what) + " of " + std::to_string(n) +
                                     " bytes runs past the end of the file (" + std::to_string(*size) + " bytes)");
        in.seekg(static_cast<std::streamoff>(pos + n));
    } else {
        if (n > kMaxStreamSkip)
            throwFileError(file, std::string(what) + " of " + std::to_string(n) +
                                     " bytes is too large for a device or pipe (at most " +
                                     std::to_string(kMaxStreamSkip) + ")");
        in.ignore(static_cast<std::streamsize>(n));
        if (static_cast<std::size_t>(in.gcount()) != n)
            throwFileError(file,
                           std::string(what) + " of " + std::to_string(n) + " bytes runs past the end of the data");
    }
    pos += n;
}

// Skips `lines` text lines, at most kMaxSkippedLineBytes in all; advances `pos`.
void skipLines(std::ifstream& in, long long lines, std::size_t& pos, const std::string& file) {
    std::size_t used = 0;
    for (long long l = 0; l < lines; ++l) {
        in.ignore(static_cast<std::streamsize>(kMaxSkippedLineBytes - used + 1), '\n');
        used += static_cast<std::size_t>(in.gcount());
        if (used > kMaxSkippedLineBytes)
            throwFileError(file, "'line skip: " + std::to_string(lines) + "' skips more than " +
                                     std::to_string(kMaxSkippedLineBytes) + " bytes of text");
        if (in.eof()) throwFileError(file, "fewer lines than 'line skip: " + std::to_string(lines) + "'");
    }
    pos += used;
}

std::string truncated(std::size_t needed, std::size_t present, std::size_t skipped) {
    return "truncated voxel data: " + std::to_string(needed) + " bytes needed" +
           (skipped ? " after " + std::to_string(skipped) + " skipped" : std::string()) + ", " +
           std::to_string(present) + " present";
}

// Exactly `needed` bytes from `in`, grown chunk by chunk so that memory follows the bytes really read.
std::string readBytes(std::ifstream& in, std::size_t needed, std::size_t skipped, const std::string& file) {
    std::string out;
    while (out.size() < needed) {
        const std::size_t before = out.size();
        out.resize(before + std::min(kReadChunk, needed - before));
        in.read(out.data() + before, static_cast<std::streamsize>(out.size() - before));
        out.resize(before + static_cast<std::size_t>(in.gcount()));
        if (out.size() == before) throwFileError(file, truncated(needed, before, skipped));
    }
    return out;
}

// `count` numbers separated by whitespace or commas, as native float32 bytes.
std::string readAscii(std::ifstream& in, std::size_t count, const std::string& file) {
    std::string out;
    std::string word;
    for (std::size_t i = 0; i < count; ++i) {
        int c = in.get();
        while (c == ',' || (c != EOF && std::isspace(c))) c = in.get();
        word.clear();
        while (c != EOF && c != ',' && !std::isspace(c) && word.size() < 64) {
            word += static_cast<char>(c);
            c = in.get();
        }
        if (word.empty())
            throwFileError(file, "truncated ascii data: " + std::to_string(count) + " values needed, " +
                                     std::to_string(i) + " present");
        char* end = nullptr;
        const float v = std::strtof(word.c_str(), &end);
        if (end != word.c_str() + word.size()) {
            std::string shown = word.substr(0, 20);  // binary junk shown as '?'
            for (char& ch : shown)
                if (!std::isprint(static_cast<unsigned char>(ch))) ch = '?';
            throwFileError(file, "ascii data: value " + std::to_string(i) + " '" + shown + "' is not a number");
        }
        out.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    return out;
}

}  // namespace

std::string readVoxelData(const std::string& file, const VoxelDataLayout& layout) {
    std::ifstream in = openForReading(file);
    const std::optional<std::size_t> size = regularFileSize(file);
    std::size_t pos = 0;
    skipBytes(in, layout.offset, pos, size, file, layout.offsetName.c_str());
    skipLines(in, layout.lineSkip, pos, file);
    const std::size_t needed = layout.values * layout.valueBytes;
    if (layout.byteSkip == -1) {
        if (layout.encoding != DataEncoding::Raw) throwFileError(file, "'byte skip: -1' is only allowed with raw data");
        if (!size) throwFileError(file, "'byte skip: -1' needs a regular file, not a device or pipe");
        if (*size - pos < needed) throwFileError(file, truncated(needed, *size - pos, 0));
        in.seekg(static_cast<std::streamoff>(*size - needed));
        return readBytes(in, needed, 0, file);
    }
    if (layout.byteSkip < 0) throwFileError(file, "byte skip must be -1 or more");
    const auto skip = static_cast<std::size_t>(layout.byteSkip);
    if (layout.encoding == DataEncoding::Gzip) return inflateGzip(in, skip, needed, file);
    skipBytes(in, skip, pos, size, file, "byte skip");
    if (layout.encoding == DataEncoding::Ascii) return readAscii(in, layout.values, file);
    if (size) {
        if (*size - pos < needed) throwFileError(file, truncated(needed, *size - pos, pos));
        if (*size - pos > needed)
            logWarning(file + ": " + std::to_string(*size - pos - needed) + " bytes after the " +
                       std::to_string(needed) + " bytes of voxel data are ignored");
    }
    return readBytes(in, needed, pos, file);
}

}  // namespace likeness::volume::detail

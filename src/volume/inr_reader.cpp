#include "volume/inr_reader.h"

#include <algorithm>
#include <fstream>
#include <map>

#include "core/error.h"
#include "volume/gzip_decompress.h"
#include "volume/header_fields.h"
#include "volume/raw_reader.h"
#include "volume/volume_limits.h"
#include "volume/voxel_data_file.h"

namespace likeness::volume {
namespace {

using namespace detail;

VoxelType inrType(const std::string& type, long long bits, const std::string& path) {
    const std::string t = toLower(type);
    if (t == "float") {
        if (bits == 32) return VoxelType::Float32;
        if (bits == 64) return VoxelType::Float64;
    } else if (t == "unsigned fixed") {
        if (bits == 8) return VoxelType::UInt8;
        if (bits == 16) return VoxelType::UInt16;
        if (bits == 32) return VoxelType::UInt32;
    } else if (t == "signed fixed") {
        if (bits == 8) return VoxelType::Int8;
        if (bits == 16) return VoxelType::Int16;
        if (bits == 32) return VoxelType::Int32;
    } else {
        throwFileError(path, "unsupported TYPE '" + type + "' (unsigned fixed, signed fixed or float expected)");
    }
    throwFileError(path, "unsupported PIXSIZE " + std::to_string(bits) + " bits for TYPE '" + type + "'");
}

bool isGzip(std::istream& in) {
    unsigned char magic[2] = {};
    in.read(reinterpret_cast<char*>(magic), 2);
    const bool gzip = in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
    in.clear();
    in.seekg(0);
    return gzip;
}

// The header's 256-byte blocks up to the one holding "##}\n" (or the end of the data), at most
// kMaxHeaderBytes; `read(buffer, n)` returns the bytes it read.
template <typename Read>
std::string readHeaderBlocks(Read read) {
    std::string header;
    char block[256];
    while (header.size() < kMaxHeaderBytes) {
        const std::size_t got = read(block, sizeof block);
        const std::size_t from = header.size() > 3 ? header.size() - 3 : 0;  // the end mark may straddle blocks
        header.append(block, got);
        if (got < sizeof block || header.find("##}\n", from) != std::string::npos) break;
    }
    return header;
}

}  // namespace

Volume readInr(const std::string& path) {
    std::ifstream in = openForReading(path);
    const bool gzip = isGzip(in);
    std::string bytes;  // the header only; the voxels are read once its layout is known
    if (gzip) {
        GzipInflater inflater(in, path);
        bytes = readHeaderBlocks([&](char* out, std::size_t n) { return inflater.read(out, n); });
    } else {
        bytes = readHeaderBlocks([&](char* out, std::size_t n) {
            in.read(out, static_cast<std::streamsize>(n));
            return static_cast<std::size_t>(in.gcount());
        });
    }
    static const std::string kMagic = "#INRIMAGE-4#{";
    if (bytes.compare(0, kMagic.size(), kMagic) != 0) throwFileError(path, "not an Inrimage file (no '#INRIMAGE-4#{')");
    const std::size_t close = bytes.find("##}\n");
    if (close == std::string::npos) throwFileError(path, "header is not terminated by '##}'");
    const std::size_t dataOffset = close + 4;
    if (dataOffset % 256 != 0)
        throwFileError(path, "header is " + std::to_string(dataOffset) + " bytes, not a multiple of 256");

    std::map<std::string, std::string> fields;
    std::size_t pos = kMagic.size();
    while (pos < close) {
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string::npos || end > close) end = close;
        const std::string line = trim(bytes.substr(pos, end - pos));
        pos = end + 1;
        if (line.empty() || line[0] == '#') continue;
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos) throwFileError(path, "malformed header line '" + line + "'");
        fields[toUpper(trim(line.substr(0, eq)))] = trim(line.substr(eq + 1));
    }
    auto get = [&](const char* name) -> const std::string* {
        const auto it = fields.find(name);
        return it == fields.end() ? nullptr : &it->second;
    };
    auto require = [&](const char* name) -> const std::string& {
        const std::string* v = get(name);
        if (!v) throwFileError(path, std::string("missing required field '") + name + "'");
        return *v;
    };

    RawOptions layout;
    const char* dimNames[3] = {"XDIM", "YDIM", "ZDIM"};
    for (int a = 0; a < 3; ++a) {
        const long long n = parseInteger(require(dimNames[a]), path, dimNames[a]);
        if (n < 1 || n > 10000000)
            throwFileError(path, std::string(dimNames[a]) + " " + std::to_string(n) + " is invalid");
        layout.dims[a] = static_cast<int>(n);
    }
    const std::size_t total = checkedVoxelCount(layout.dims, path);
    if (const std::string* v = get("VDIM"))
        if (parseInteger(*v, path, "VDIM") != 1) throwFileError(path, "VDIM " + *v + " is not supported (1 expected)");
    const std::string& pixsize = require("PIXSIZE");
    const std::vector<std::string> words = splitWords(pixsize);
    if (words.empty()) throwFileError(path, "PIXSIZE is empty");
    layout.type = inrType(require("TYPE"), parseInteger(words[0], path, "PIXSIZE"), path);
    const char* spacingNames[3] = {"VX", "VY", "VZ"};
    const char* originNames[3] = {"XO", "YO", "ZO"};
    for (int a = 0; a < 3; ++a) {
        if (const std::string* v = get(spacingNames[a])) {
            layout.spacing[a] = parseNumber(*v, path, spacingNames[a]);
            checkSpacing(layout.spacing[a], path, spacingNames[a]);
        }
        if (const std::string* v = get(originNames[a])) {
            layout.origin[a] = parseNumber(*v, path, originNames[a]);
            checkOrigin(Vec3(layout.origin[a], 0, 0), path, originNames[a]);
        }
    }
    if (const std::string* cpu = get("CPU")) {
        const std::string c = toLower(*cpu);
        if (c == "decm" || c == "alpha" || c == "pc")
            layout.endian = Endian::Little;
        else if (c == "sun" || c == "sgi")
            layout.endian = Endian::Big;
        else
            throwFileError(path, "unknown CPU '" + *cpu + "' (decm, alpha, pc, sun or sgi expected)");
    } else if (voxelSize(layout.type) > 1) {
        throwFileError(path, "missing field 'CPU' (byte order) for multi-byte voxels");
    }
    VoxelDataLayout data;
    data.offset = gzip ? 0 : dataOffset;
    data.byteSkip = gzip ? static_cast<long long>(dataOffset) : 0;  // decompressed bytes for .inr.gz
    data.encoding = gzip ? DataEncoding::Gzip : DataEncoding::Raw;
    data.values = total;
    data.valueBytes = voxelSize(layout.type);
    in.close();
    return volumeFromBytes(readVoxelData(path, data), 0, layout, path);
}

}  // namespace likeness::volume

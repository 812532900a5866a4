#include "volume/nrrd_reader.h"

#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "core/error.h"
#include "core/text_lines.h"
#include "volume/gzip_decompress.h"
#include "volume/header_fields.h"
#include "volume/raw_reader.h"
#include "volume/slice_file_pattern.h"
#include "volume/volume_limits.h"
#include "volume/voxel_data_file.h"

namespace likeness::volume {
namespace {

using namespace detail;

using Encoding = DataEncoding;

struct Header {
    std::map<std::string, std::string> fields;  // lower-case field name -> value
    std::vector<std::string> listedFiles;       // lines after "data file: LIST"
    std::size_t dataOffset = 0;                 // first byte after the header (attached data)
};

Header parseHeader(const std::string& text, const std::string& path) {
    if (text.compare(0, 7, "NRRD000") != 0) throwFileError(path, "not a NRRD file (no 'NRRD000x' magic line)");
    Header h;
    std::size_t pos = text.find('\n');
    if (pos == std::string::npos) throwFileError(path, "header has only the magic line");
    ++pos;
    bool inList = false;
    TextLines lines(text, pos);
    std::string_view row;
    bool ended = false;
    while (lines.next(row)) {
        const std::string line(row);
        if (line.empty()) {  // the blank line ending an attached header
            ended = true;
            break;
        }
        if (inList) {
            h.listedFiles.push_back(trim(line));
            continue;
        }
        if (line[0] == '#') continue;
        if (line.find(":=") != std::string::npos) continue;  // key/value pairs carry no geometry
        const std::size_t colon = line.find(": ");
        if (colon == std::string::npos) throwFileError(path, "malformed header line '" + line + "'");
        std::string name = toLower(trim(line.substr(0, colon)));
        if (name == "datafile") name = "data file";
        if (name == "lineskip") name = "line skip";
        if (name == "byteskip") name = "byte skip";
        const std::string value = trim(line.substr(colon + 2));
        h.fields[name] = value;
        if (name == "data file") {
            const std::vector<std::string> words = splitWords(value);
            inList = !words.empty() && words[0] == "LIST";
        }
    }
    if (!ended) checkHeaderComplete(text, path);
    h.dataOffset = lines.offset();
    return h;
}

const std::string* field(const Header& h, const std::string& name) {
    const auto it = h.fields.find(name);
    return it == h.fields.end() ? nullptr : &it->second;
}

std::optional<VoxelType> voxelTypeFromName(const std::string& name) {
    static const std::map<std::string, VoxelType> types = {
        {"signed char", VoxelType::Int8},
        {"int8", VoxelType::Int8},
        {"int8_t", VoxelType::Int8},
        {"uchar", VoxelType::UInt8},
        {"unsigned char", VoxelType::UInt8},
        {"uint8", VoxelType::UInt8},
        {"uint8_t", VoxelType::UInt8},
        {"short", VoxelType::Int16},
        {"short int", VoxelType::Int16},
        {"signed short", VoxelType::Int16},
        {"signed short int", VoxelType::Int16},
        {"int16", VoxelType::Int16},
        {"int16_t", VoxelType::Int16},
        {"ushort", VoxelType::UInt16},
        {"unsigned short", VoxelType::UInt16},
        {"unsigned short int", VoxelType::UInt16},
        {"uint16", VoxelType::UInt16},
        {"uint16_t", VoxelType::UInt16},
        {"int", VoxelType::Int32},
        {"signed int", VoxelType::Int32},
        {"int32", VoxelType::Int32},
        {"int32_t", VoxelType::Int32},
        {"uint", VoxelType::UInt32},
        {"unsigned int", VoxelType::UInt32},
        {"uint32", VoxelType::UInt32},
        {"uint32_t", VoxelType::UInt32},
        {"float", VoxelType::Float32},
        {"double", VoxelType::Float64},
    };
    const auto it = types.find(toLower(name));
    if (it == types.end()) return std::nullopt;
    return it->second;
}

Encoding encodingFromName(const std::string& name, const std::string& path) {
    const std::string e = toLower(name);
    if (e == "raw") return Encoding::Raw;
    if (e == "ascii" || e == "text" || e == "txt") return Encoding::Ascii;
    if (e == "gzip" || e == "gz") {
        if (!gzipAvailable()) throwFileError(path, "unsupported encoding 'gzip' (this build has no zlib)");
        return Encoding::Gzip;
    }
    throwFileError(path, "unsupported encoding '" + name + "' (raw, ascii or gzip expected)");
}

Vec3 parseVector(const std::string& text, const std::string& path, const std::string& fieldName) {
    const std::string t = trim(text);
    if (t.size() < 2 || t.front() != '(' || t.back() != ')')
        throwFileError(path, fieldName + ": '" + text + "' is not a (x,y,z) vector");
    const std::vector<double> v = parseNumbers(t, 3, path, fieldName);
    return Vec3(v[0], v[1], v[2]);
}

}  // namespace

Volume readNrrd(const std::string& path) {
    const std::string text = readHeaderText(path);
    const Header h = parseHeader(text, path);
    auto require = [&](const std::string& name) -> const std::string& {
        const std::string* v = field(h, name);
        if (!v) throwFileError(path, "missing required field '" + name + "'");
        return *v;
    };

    const std::string& typeName = require("type");
    const std::optional<VoxelType> type = voxelTypeFromName(typeName);
    if (!type) throwFileError(path, "unsupported type '" + typeName + "' (int8..uint32, float or double expected)");
    const long long dimension = parseInteger(require("dimension"), path, "dimension");
    if (dimension != 3 && dimension != 2)
        throwFileError(path, "dimension " + std::to_string(dimension) + " is not supported (3 expected)");
    const auto dim = static_cast<std::size_t>(dimension);
    const std::vector<double> sizes = parseNumbers(require("sizes"), dim, path, "sizes");
    RawOptions layout;
    layout.type = *type;
    layout.dims = Vec3i::Ones();
    for (std::size_t a = 0; a < dim; ++a) {
        if (sizes[a] < 1 || sizes[a] != std::floor(sizes[a]) || sizes[a] > 1e7)
            throwFileError(path, "sizes: axis " + std::to_string(a) + " has invalid size " + std::to_string(sizes[a]));
        layout.dims[static_cast<int>(a)] = static_cast<int>(sizes[a]);
    }
    const std::size_t total = checkedVoxelCount(layout.dims, path);

    if (const std::string* directions = field(h, "space directions")) {
        const std::vector<std::string> vectors = splitWords(*directions);
        std::vector<std::string> joined;  // "(1, 0, 0)" may contain spaces: regroup by parentheses
        for (const std::string& w : vectors) {
            if (!joined.empty() && joined.back().find(')') == std::string::npos)
                joined.back() += w;
            else
                joined.push_back(w);
        }
        if (joined.size() != dim)
            throwFileError(path, "space directions: expected " + std::to_string(dim) + " vectors, found " +
                                     std::to_string(joined.size()));
        for (std::size_t a = 0; a < dim; ++a) {
            if (joined[a] == "none") throwFileError(path, "space directions: non-spatial axis 'none' is not supported");
            const Vec3 d = parseVector(joined[a], path, "space directions");
            const double len = d.norm();
            checkSpacing(len, path, "space directions: axis " + std::to_string(a));
            layout.spacing[static_cast<int>(a)] = len;
            layout.direction.col(static_cast<int>(a)) = d / len;
        }
    } else if (const std::string* spacings = field(h, "spacings")) {
        const std::vector<double> s = parseNumbers(*spacings, dim, path, "spacings");
        for (std::size_t a = 0; a < dim; ++a) {
            checkSpacing(s[a], path, "spacings: axis " + std::to_string(a));
            layout.spacing[static_cast<int>(a)] = s[a];
        }
    }
    checkDirections(layout.direction, path, "space directions");
    if (const std::string* origin = field(h, "space origin")) {
        layout.origin = parseVector(*origin, path, "space origin");
        checkOrigin(layout.origin, path, "space origin");
    }

    const Encoding encoding = encodingFromName(require("encoding"), path);
    if (voxelSize(*type) > 1 && encoding != Encoding::Ascii) {
        const std::string e = toLower(require("endian"));
        if (e == "little")
            layout.endian = Endian::Little;
        else if (e == "big")
            layout.endian = Endian::Big;
        else
            throwFileError(path, "endian: '" + e + "' is not little or big");
    }
    const long long lineSkip = field(h, "line skip") ? parseInteger(*field(h, "line skip"), path, "line skip") : 0;
    const long long byteSkip = field(h, "byte skip") ? parseInteger(*field(h, "byte skip"), path, "byte skip") : 0;
    if (lineSkip < 0) throwFileError(path, "line skip must not be negative");
    if (byteSkip < -1) throwFileError(path, "byte skip must be -1 or more");

    // Which files hold the data, and how many voxels each: a file count is checked against 'sizes'
    // before any list of names is built.
    std::vector<std::string> files;
    long long subdim = -1;
    auto voxelsPerFile = [&](std::size_t fileCount) {
        if (subdim == -1) subdim = fileCount == 1 ? dimension : dimension - 1;
        if (subdim < 1 || subdim > dimension)
            throwFileError(
                path, "data file: subdim " + std::to_string(subdim) + " is outside 1.." + std::to_string(dimension));
        std::size_t perFile = 1;
        for (long long a = 0; a < subdim; ++a) perFile *= static_cast<std::size_t>(layout.dims[static_cast<int>(a)]);
        if (perFile * fileCount != total)
            throwFileError(path, "data file: " + std::to_string(fileCount) + " files of " + std::to_string(perFile) +
                                     " voxels do not make the " + std::to_string(total) + " voxels of 'sizes'");
        return perFile;
    };
    std::size_t perFile = total;
    const std::string folder = folderOf(path);
    if (const std::string* dataFile = field(h, "data file")) {
        const std::vector<std::string> words = splitWords(*dataFile);
        if (words.empty()) throwFileError(path, "data file: empty");
        if (words[0] == "LIST") {
            if (words.size() > 1) subdim = parseInteger(words[1], path, "data file subdim");
            for (const std::string& name : h.listedFiles) files.push_back(resolvePath(folder, name));
            if (files.empty()) throwFileError(path, "data file: LIST is followed by no file names");
        } else if (words.size() >= 4 && words[0].find('%') != std::string::npos) {
            const long long lo = parseInteger(words[1], path, "data file min");
            const long long hi = parseInteger(words[2], path, "data file max");
            const long long step = parseInteger(words[3], path, "data file step");
            if (words.size() > 4) subdim = parseInteger(words[4], path, "data file subdim");
            if (words.size() > 5) throwFileError(path, "data file: too many words in '" + *dataFile + "'");
            perFile = voxelsPerFile(sliceFileCount(lo, hi, step, path));
            for (const std::string& name : expandSliceFilePattern(words[0], lo, hi, step, path))
                files.push_back(resolvePath(folder, name));
        } else {
            files.push_back(resolvePath(folder, trim(*dataFile)));
        }
        perFile = voxelsPerFile(files.size());
    }

    VoxelDataLayout data;
    data.lineSkip = lineSkip;
    data.byteSkip = byteSkip;
    data.encoding = encoding;
    data.values = perFile;
    data.valueBytes = encoding == Encoding::Ascii ? sizeof(float) : voxelSize(*type);
    std::string payload;
    if (files.empty()) {
        data.offset = h.dataOffset;
        payload = readVoxelData(path, data);
    } else {
        for (const std::string& file : files) {
            try {
                payload += readVoxelData(file, data);
            } catch (const Error& e) {
                throwFileError(path, std::string("data file: ") + e.what());
            }
        }
    }
    if (encoding == Encoding::Ascii) {
        layout.type = VoxelType::Float32;
        layout.endian = nativeEndian();
    }
    return volumeFromBytes(payload, 0, layout, path);
}

}  // namespace likeness::volume

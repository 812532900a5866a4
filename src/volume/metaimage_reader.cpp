#include "volume/metaimage_reader.h"

#include <algorithm>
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

std::optional<VoxelType> elementType(const std::string& name) {
    static const std::map<std::string, VoxelType> types = {
        {"MET_CHAR", VoxelType::Int8},      {"MET_UCHAR", VoxelType::UInt8},  {"MET_SHORT", VoxelType::Int16},
        {"MET_USHORT", VoxelType::UInt16},  {"MET_INT", VoxelType::Int32},    {"MET_UINT", VoxelType::UInt32},
        {"MET_LONG", VoxelType::Int32},     {"MET_ULONG", VoxelType::UInt32}, {"MET_FLOAT", VoxelType::Float32},
        {"MET_DOUBLE", VoxelType::Float64},
    };
    const auto it = types.find(name);
    if (it == types.end()) return std::nullopt;
    return it->second;
}

}  // namespace

Volume readMetaImage(const std::string& path) {
    const std::string text = readHeaderText(path);
    std::map<std::string, std::string> fields;
    std::vector<std::string> listed;
    std::size_t dataOffset = std::string::npos;
    bool inList = false;
    TextLines lines(text);
    std::string_view row;
    while (lines.next(row)) {
        const std::string line = trim(std::string(row));
        if (inList) {
            if (!line.empty()) listed.push_back(line);
            continue;
        }
        if (line.empty()) continue;
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos) throwFileError(path, "malformed header line '" + line.substr(0, 80) + "'");
        const std::string key = trim(line.substr(0, eq));
        const std::string value = trim(line.substr(eq + 1));
        fields[key] = value;
        if (key == "ElementDataFile") {  // always the last field
            if (value == "LIST" || value.rfind("LIST ", 0) == 0)
                inList = true;
            else {
                dataOffset = lines.offset();
                break;
            }
        }
    }
    if (dataOffset == std::string::npos) checkHeaderComplete(text, path);
    auto get = [&](std::initializer_list<const char*> names) -> const std::string* {
        for (const char* n : names) {
            const auto it = fields.find(n);
            if (it != fields.end()) return &it->second;
        }
        return nullptr;
    };
    auto require = [&](const char* name) -> const std::string& {
        const std::string* v = get({name});
        if (!v) throwFileError(path, std::string("missing required field '") + name + "'");
        return *v;
    };

    const long long ndims = parseInteger(require("NDims"), path, "NDims");
    if (ndims != 3 && ndims != 2)
        throwFileError(path, "NDims " + std::to_string(ndims) + " is not supported (3 expected)");
    const auto dim = static_cast<std::size_t>(ndims);
    RawOptions layout;
    layout.dims = Vec3i::Ones();
    const std::vector<double> sizes = parseNumbers(require("DimSize"), dim, path, "DimSize");
    for (std::size_t a = 0; a < dim; ++a) {
        if (sizes[a] < 1 || sizes[a] > 1e7 || sizes[a] != static_cast<double>(static_cast<long long>(sizes[a])))
            throwFileError(path, "DimSize: axis " + std::to_string(a) + " has invalid size");
        layout.dims[static_cast<int>(a)] = static_cast<int>(sizes[a]);
    }
    const std::size_t total = checkedVoxelCount(layout.dims, path);
    if (const std::string* s = get({"ElementSpacing", "ElementSize"})) {
        const std::vector<double> v = parseNumbers(*s, dim, path, "ElementSpacing");
        for (std::size_t a = 0; a < dim; ++a) {
            checkSpacing(v[a], path, "ElementSpacing");
            layout.spacing[static_cast<int>(a)] = v[a];
        }
    }
    if (const std::string* s = get({"Offset", "Origin", "Position"})) {
        const std::vector<double> v = parseNumbers(*s, dim, path, "Offset");
        for (std::size_t a = 0; a < dim; ++a) layout.origin[static_cast<int>(a)] = v[a];
        checkOrigin(layout.origin, path, "Offset");
    }
    if (const std::string* s = get({"TransformMatrix", "Rotation", "Orientation"})) {
        const std::vector<double> v = parseNumbers(*s, dim * dim, path, "TransformMatrix");
        for (std::size_t a = 0; a < dim; ++a)
            for (std::size_t b = 0; b < dim; ++b)
                layout.direction(static_cast<int>(b), static_cast<int>(a)) = v[a * dim + b];
        checkDirections(layout.direction, path, "TransformMatrix");
    }
    const std::string& typeName = require("ElementType");
    const std::optional<VoxelType> type = elementType(typeName);
    if (!type) throwFileError(path, "unsupported ElementType '" + typeName + "' (MET_CHAR..MET_DOUBLE expected)");
    layout.type = *type;
    if (const std::string* channels = get({"ElementNumberOfChannels"}))
        if (parseInteger(*channels, path, "ElementNumberOfChannels") != 1)
            throwFileError(path, "ElementNumberOfChannels " + *channels + " is not supported (1 expected)");
    if (const std::string* msb = get({"ElementByteOrderMSB", "BinaryDataByteOrderMSB"}))
        layout.endian = parseBool(*msb, path, "ElementByteOrderMSB") ? Endian::Big : Endian::Little;
    const bool compressed = get({"CompressedData"}) && parseBool(*get({"CompressedData"}), path, "CompressedData");
    if (compressed && !gzipAvailable()) throwFileError(path, "unsupported CompressedData (this build has no zlib)");
    const long long headerSize = get({"HeaderSize"}) ? parseInteger(*get({"HeaderSize"}), path, "HeaderSize") : 0;
    if (headerSize < -1) throwFileError(path, "HeaderSize must be -1 or more");

    const std::size_t totalBytes = total * voxelSize(layout.type);
    const std::string& dataFile = require("ElementDataFile");
    const std::string folder = folderOf(path);
    // One file's data after HeaderSize (counted in the stored, possibly compressed, bytes).
    VoxelDataLayout data;
    data.byteSkip = headerSize == -1 ? -1 : 0;
    data.encoding = compressed ? DataEncoding::Gzip : DataEncoding::Raw;
    if (compressed && headerSize == -1) throwFileError(path, "HeaderSize -1 cannot be used with compressed data");
    auto dataOf = [&](const std::string& file, std::size_t offset, std::size_t bytes) {
        data.offset = offset + static_cast<std::size_t>(std::max(headerSize, 0ll));
        data.offsetName = offset > 0 ? "header + HeaderSize" : "HeaderSize";
        data.values = bytes / voxelSize(layout.type);
        data.valueBytes = voxelSize(layout.type);
        return readVoxelData(file, data);
    };

    std::vector<std::string> files;
    const std::vector<std::string> words = splitWords(dataFile);
    if (dataFile == "LOCAL") {
        if (dataOffset == std::string::npos) throwFileError(path, "no data after 'ElementDataFile = LOCAL'");
        return volumeFromBytes(dataOf(path, dataOffset, totalBytes), 0, layout, path);
    }
    // A file count must divide the voxels evenly, checked before any list of names is built.
    auto checkFileCount = [&](std::size_t count) {
        if (count == 0 || total % count != 0)
            throwFileError(path, "ElementDataFile: " + std::to_string(count) + " files cannot hold " +
                                     std::to_string(total) + " voxels evenly");
    };
    if (!words.empty() && words[0] == "LIST") {
        for (const std::string& name : listed) files.push_back(resolvePath(folder, name));
    } else if (words.size() >= 4 && words[0].find('%') != std::string::npos) {
        const long long lo = parseInteger(words[1], path, "ElementDataFile min");
        const long long hi = parseInteger(words[2], path, "ElementDataFile max");
        const long long step = parseInteger(words[3], path, "ElementDataFile step");
        checkFileCount(sliceFileCount(lo, hi, step, path));
        for (const std::string& name : expandSliceFilePattern(words[0], lo, hi, step, path))
            files.push_back(resolvePath(folder, name));
    } else {
        files.push_back(resolvePath(folder, dataFile));
    }
    checkFileCount(files.size());
    const std::size_t perFile = totalBytes / files.size();
    std::string payload;
    for (const std::string& file : files) {
        try {
            payload += dataOf(file, 0, perFile);
        } catch (const Error& e) {
            throwFileError(path, std::string("ElementDataFile: ") + e.what());
        }
    }
    return volumeFromBytes(payload, 0, layout, path);
}

}  // namespace likeness::volume

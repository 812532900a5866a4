#include "volume/read_volume.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "volume/dicom_series_reader.h"
#include "volume/header_fields.h"
#include "volume/inr_reader.h"
#include "volume/metaimage_reader.h"
#include "volume/nrrd_reader.h"

namespace likeness::volume {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// DICOM Part 10 files carry "DICM" after a 128-byte preamble, whatever their name.
bool hasDicomMagic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    return in.seekg(128) && in.read(magic, 4) && std::string(magic, 4) == "DICM";
}

}  // namespace

Volume readVolume(const std::string& path, const ReadVolumeOptions& options) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return readDicomSeries(path);
    const std::string p = detail::toLower(path);
    if (endsWith(p, ".dcm") || endsWith(p, ".dicom")) return readDicomSeries(path);
    if (endsWith(p, ".nrrd") || endsWith(p, ".nhdr")) return readNrrd(path);
    if (endsWith(p, ".mhd") || endsWith(p, ".mha")) return readMetaImage(path);
    if (endsWith(p, ".inr") || endsWith(p, ".inr.gz")) return readInr(path);
    if (options.raw) return readRaw(path, *options.raw);
    if (hasDicomMagic(path)) return readDicomSeries(path);
    throwFileError(path, "unknown volume format (expected a DICOM folder or file, .nrrd, .nhdr, .mhd, .mha, .inr or a raw layout)");
}

}  // namespace likeness::volume

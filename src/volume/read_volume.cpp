#include "volume/read_volume.h"

#include "core/error.h"
#include "volume/header_fields.h"
#include "volume/inr_reader.h"
#include "volume/metaimage_reader.h"
#include "volume/nrrd_reader.h"

namespace likeness::volume {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Volume readVolume(const std::string& path, const ReadVolumeOptions& options) {
    const std::string p = detail::toLower(path);
    if (endsWith(p, ".nrrd") || endsWith(p, ".nhdr")) return readNrrd(path);
    if (endsWith(p, ".mhd") || endsWith(p, ".mha")) return readMetaImage(path);
    if (endsWith(p, ".inr") || endsWith(p, ".inr.gz")) return readInr(path);
    if (options.raw) return readRaw(path, *options.raw);
    throwFileError(path, "unknown volume format (expected .nrrd, .nhdr, .mhd, .mha, .inr or a raw layout)");
}

}  // namespace likeness::volume

#pragma once
// One entry point for every volume format: a folder, a .dcm/.dicom file or any file with the DICOM
// "DICM" preamble -> readDicomSeries (the folder's series); otherwise by extension (case-insensitive):
// .nrrd/.nhdr -> readNrrd, .mhd/.mha -> readMetaImage, .inr/.inr.gz -> readInr, anything else ->
// readRaw with the caller's layout.

#include <optional>
#include <string>

#include "volume/raw_reader.h"
#include "volume/volume.h"

namespace likeness::volume {

struct ReadVolumeOptions {
    // Layout for headerless files (.raw, .bin, ...). Unset by default: such files are then an error.
    std::optional<RawOptions> raw;
};

// Throws Error naming the file for unknown extensions without a raw layout, and everything the
// format readers throw.
Volume readVolume(const std::string& path, const ReadVolumeOptions& options = {});

}  // namespace likeness::volume

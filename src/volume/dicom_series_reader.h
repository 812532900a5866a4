#pragma once
// DICOM CT series (one file per slice, any file names) read with GDCM: the folder's files are grouped
// by Series Instance UID and the series with the most slices is read. Slices are ordered by Image
// Position (Patient) along the slice normal (row x column direction of Image Orientation (Patient));
// the volume keeps the scanner frame (origin = first slice's position, direction = the orientation),
// and values are Rescale Slope x stored + Rescale Intercept (Hounsfield units for CT).

#include <string>

#include "volume/volume.h"

namespace likeness::volume {

struct DicomSeriesOptions {
    // Largest allowed deviation of a slice gap from the mean gap, as a fraction of the mean gap
    // (scanners round positions to ~0.01 mm; gantry-tilted or gapped series exceed this).
    double spacingTolerance = 0.01;
};

// `path` is a folder of DICOM files, or one file of the series (meaning its folder). Not recursive.
// hounsfield() is true for Modality CT. Throws Error naming the folder (or file) for: no such folder,
// an empty folder, no DICOM image files, mixed slice sizes or orientations, two slices at one position,
// non-uniform slice gaps, missing or unreadable pixel data, and colour or multi-frame images.
Volume readDicomSeries(const std::string& path, const DicomSeriesOptions& options = {});

}  // namespace likeness::volume

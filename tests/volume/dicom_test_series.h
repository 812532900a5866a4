#pragma once
// Synthetic CT series written with GDCM's writer, for the DICOM reader and CLI tests: int16 slices
// with a rescale slope and intercept, any orientation, written in shuffled file order.

#include <functional>
#include <string>

#include "core/types.h"

namespace likeness::testing {

struct DicomTestSeries {
    Vec3i dims = Vec3i(64, 64, 20);           // columns, rows, slices
    Vec3 spacing = Vec3(0.6, 0.7, 1.5);       // between columns, between rows, between slices (mm)
    Vec3 origin = Vec3(-19.0, -22.0, -14.0);  // Image Position (Patient) of slice 0, mm
    Mat3 direction = Mat3::Identity();        // columns: row direction, column direction, slice step
    double slope = 2.0, intercept = -1024.0;  // HU = slope * stored + intercept
    std::string seriesUid = "1.2.826.0.1.3680043.2.1125.77.1";
    std::string modality = "CT";
    unsigned shuffleSeed = 7;  // file k holds slice perm[k]; 0 keeps slice order
    // Hounsfield units at a patient point (mm); rounded to what the stored int16 can hold.
    std::function<double(const Vec3&)> hu;
};

// Writes one file per slice into `folder` (names "IM<nnnn>" in shuffled slice order, no extension),
// all but the slices listed in `skip`.
void writeDicomTestSeries(const std::string& folder, const DicomTestSeries& series, const std::vector<int>& skip = {});

// A DICOM CT file with the geometry of the series' last slice but no pixel data.
void writeDicomWithoutPixels(const std::string& file, const DicomTestSeries& series);

// Air (-1000 HU) around a ball of soft tissue (40 HU, radius 13 mm) around a bone ball (1000 HU,
// radius 8 mm), centred at `centre`: the skin encloses the skull.
std::function<double(const Vec3&)> headPhantom(const Vec3& centre = Vec3::Zero());

}  // namespace likeness::testing

#pragma once
// A walk over a DICOM file's elements before GDCM reads it. GDCM (Debian's build keeps its assertions)
// aborts the program on some broken files and allocates whatever length an element declares, so the DICOM
// reader leaves a file this walk refuses out of the series, with a warning.
#include <string>
#include <string_view>

namespace likeness::volume::detail {

// Why `file` is not a sound DICOM Part 10 file, or empty when the walk finds nothing wrong. Only Part 10
// files are read: the "DICM" preamble at byte 128, then the file meta information (group 0002, explicit VR
// little endian, each element's VR the standard's, no element past the end), then the data set, whose
// top-level elements (but the pixel data, which the reader checks) must not declare more bytes than the
// file holds. A file without
// the preamble (legacy ACR-NEMA, or no DICOM at all) is refused: GDCM guesses its encoding and aborts the
// program on some broken ones. Big-endian and deflated data sets and undefined lengths (sequences) end
// the walk.
std::string brokenDicomFile(const std::string& file);

// brokenDicomFile's reason for a file without the preamble (other files in a series folder, often).
inline constexpr std::string_view kNotPart10 = "not a DICOM Part 10 file (no \"DICM\" at byte 128)";

}  // namespace likeness::volume::detail

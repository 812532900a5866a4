#pragma once
// A walk over a DICOM file's elements before GDCM reads it. GDCM (Debian's build keeps its assertions)
// aborts the program on some broken files and allocates whatever length an element declares, so the DICOM
// reader leaves a file this walk refuses out of the series, with a warning.
#include <string>

namespace likeness::volume::detail {

// Why `file` is a broken DICOM file, or empty when the walk finds nothing wrong (or the file is no
// DICOM file at all; GDCM then finds no image in it). Checked: the file meta information (group 0002:
// explicit VR little endian, each element's VR the standard's, no element past the end) and the data
// set's top-level elements up to the pixel data (no length past the end of the file). A file without the
// "DICM" preamble is walked from its first byte, with an explicit VR when its first element has one.
// Refused outright, since GDCM guesses on them (and allocated gigabytes on a guess): a preamble not
// followed by group 0002, and a data set without the preamble whose first group reads big-endian.
// Big-endian and deflated data sets and undefined lengths (sequences) end the walk.
std::string brokenDicomFile(const std::string& file);

}  // namespace likeness::volume::detail

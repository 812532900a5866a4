#pragma once
// MetaImage volumes (ITK/VTK): .mhd headers with a detached ElementDataFile and .mha files with the
// data LOCAL after the header. Reads NDims (2 or 3), DimSize, ElementSpacing (else ElementSize),
// Offset (or Origin/Position), TransformMatrix (or Rotation/Orientation; triple i = axis i),
// ElementType MET_CHAR..MET_DOUBLE, ElementByteOrderMSB / BinaryDataByteOrderMSB, HeaderSize,
// CompressedData (zlib, when built with it), ElementNumberOfChannels = 1, and ElementDataFile =
// LOCAL | <file> | LIST (one name per following line) | <pattern with %d> <min> <max> <step>.

#include <string>

#include "volume/volume.h"

namespace likeness::volume {

// Throws Error naming the header or data file for bad headers, unsupported element types, sizes or
// geometry beyond volume_limits.h, and missing or truncated data; reads no more data than DimSize
// declares (a longer raw file's trailing bytes are ignored with a warning).
Volume readMetaImage(const std::string& path);

}  // namespace likeness::volume

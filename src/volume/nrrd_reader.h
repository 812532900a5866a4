#pragma once
// NRRD volumes (teem.sourceforge.net/nrrd/format.html): attached .nrrd and detached .nhdr headers.
//   types     int8 uint8 int16 uint16 int32 uint32 float double (and their C aliases: short, uchar, ...)
//   encodings raw, ascii, gzip (gzip only when built with zlib)
//   geometry  sizes; spacings, or space directions + space origin
//   data file a single file, "LIST [subdim]" followed by one name per line, or the numbered slices
//             "<format> <min> <max> <step> [<subdim>]" (format with one %d); names relative to the header
//   also      line skip, byte skip (-1 for raw: the data ends the file)
// Coordinates are kept in the header's space; dimension 2 reads as one slice (nz = 1).

#include <string>

#include "volume/volume.h"

namespace likeness::volume {

// Throws Error naming the header or data file for bad headers, unsupported types or encodings, sizes
// or geometry beyond volume_limits.h, and missing or truncated data; reads no more data than the
// header declares (trailing bytes are ignored with a warning).
Volume readNrrd(const std::string& path);

}  // namespace likeness::volume

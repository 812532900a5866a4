#pragma once
// Reading the voxel bytes of one data file (or of the data after an attached header) exactly as far as
// the header needs: a regular file's size is checked before anything is allocated, a device or pipe is
// read no further than needed, a gzip stream is inflated no further than needed (internal to the readers).

#include <cstddef>
#include <string>

namespace likeness::volume::detail {

enum class DataEncoding { Raw, Ascii, Gzip };

// Where a file's voxel data sits and how it is stored.
struct VoxelDataLayout {
    std::size_t offset = 0;             // bytes before everything else (an attached header)
    std::string offsetName = "header";  // what `offset` is, for messages ("HeaderSize", ...)
    long long lineSkip = 0;             // then text lines skipped (NRRD 'line skip')
    long long byteSkip = 0;             // then bytes skipped, decompressed bytes for gzip; -1: the data ends the file
    DataEncoding encoding = DataEncoding::Raw;
    std::size_t values = 0;      // voxel values the header declares for this file
    std::size_t valueBytes = 1;  // bytes per stored value (raw and gzip)
};

// Most text 'line skip' may skip, all lines together (1 MiB): skipping never reads a whole device.
inline constexpr std::size_t kMaxSkippedLineBytes = std::size_t(1) << 20;

// The file's `values` stored values (values x valueBytes bytes), or for ascii the values as native
// float32 bytes. Throws Error naming `file` when it cannot be opened or holds less than needed (naming
// both sizes); warns when a regular raw file holds trailing bytes beyond the data (they are ignored).
std::string readVoxelData(const std::string& file, const VoxelDataLayout& layout);

}  // namespace likeness::volume::detail

#pragma once
// Inrimage volumes (.inr, and .inr.gz when built with zlib), the format of CGAL's
// data/images/skull_2.9.inr: an ASCII header of 256-byte blocks opening with "#INRIMAGE-4#{" and
// closed by "##}\n", holding XDIM YDIM ZDIM VDIM(=1) TYPE (unsigned fixed | signed fixed | float)
// PIXSIZE ("<8|16|32|64> bits") VX VY VZ (mm) XO YO ZO (origin, optional) and CPU (decm/alpha/pc =
// little-endian, sun/sgi = big-endian); the raw voxels follow, x fastest.

#include <string>

#include "volume/volume.h"

namespace likeness::volume {

// Throws Error naming the file for bad headers, unsupported types, sizes or geometry beyond
// volume_limits.h and truncated data; a .inr.gz is inflated only as far as the header needs.
Volume readInr(const std::string& path);

}  // namespace likeness::volume

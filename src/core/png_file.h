#pragma once
// 8-bit RGB images and their PNG files (stb_image_write), shared by the CPU snapshots and the GPU renders.

#include <cstdint>
#include <string>
#include <vector>

namespace likeness {

// An 8-bit RGB image, rows from the top.
struct RgbImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // width*height*3, row-major from the top
};

// Writes `image` as PNG, atomically. Throws Error naming `path` on failure.
void writePng(const std::string& path, const RgbImage& image);

}  // namespace likeness

#include "core/png_file.h"

#include <stb_image_write.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace likeness {

void writePng(const std::string& path, const RgbImage& image) {
    std::string bytes;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, image.rgb.data(), image.width * 3))
        throw Error(path + ": could not encode the PNG image");
    writeFileAtomic(path, bytes);
}

}  // namespace likeness

#pragma once
// Shared by the studio application tests (run under xvfb-run): one hidden studio window per process, the
// sample case as a document, and image measures.

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <catch2/catch.hpp>

#include "core/png_file.h"
#include "document/case_document.h"
#include "studio/headless_render.h"
#include "studio/studio_window.h"

namespace likeness::studio::test {

namespace fs = std::filesystem;

// The process's hidden window (its GL context is current on the test thread).
inline StudioWindow& window() {
    static StudioWindow instance([] {
        WindowOptions options;
        options.visible = false;
        return options;
    }());
    return instance;
}

// The sample case's folder (LIKENESS_SAMPLE_DIR) when it holds skull.ply and template.json, else "".
inline std::string sampleFolder() {
    const char* dir = std::getenv("LIKENESS_SAMPLE_DIR");
    if (!dir || !*dir) return {};
    const fs::path p(dir);
    return fs::exists(p / "skull.ply") && fs::exists(p / "template.json") ? p.string() : std::string();
}

// The sample folder, or "" after recording the skip (a warning and a passing assertion, so a skipped test
// is not one without assertions).
inline std::string sampleFolderOrSkip() {
    const std::string sample = sampleFolder();
    if (sample.empty()) {
        WARN("the sample case is missing (tools/setup.sh; LIKENESS_SAMPLE_DIR): skipped");
        SUCCEED("skipped");
    }
    return sample;
}

// A folder under the temporary directory, emptied first.
inline fs::path scratchFolder(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("likeness_studio_app_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

// Writes $LIKENESS_STUDIO_TEST_OUT/<name>.png when that variable names a folder (to look at the renders).
inline void keep(const RgbImage& image, const std::string& name) {
    const char* dir = std::getenv("LIKENESS_STUDIO_TEST_OUT");
    if (dir && *dir && fs::is_directory(dir)) writePng(std::string(dir) + "/" + name + ".png", image);
}

// Share of pixels whose channels differ from `b`'s by more than `threshold` in sum.
inline double differingShare(const RgbImage& a, const RgbImage& b, int threshold = 12) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    std::size_t count = 0;
    for (std::size_t k = 0; k < a.rgb.size(); k += 3) {
        const int d = std::abs(a.rgb[k] - b.rgb[k]) + std::abs(a.rgb[k + 1] - b.rgb[k + 1]) +
                      std::abs(a.rgb[k + 2] - b.rgb[k + 2]);
        if (d > threshold) ++count;
    }
    return static_cast<double>(count) / (static_cast<double>(a.width) * a.height);
}

// How many distinct colours (quantised to 5 bits a channel) the image holds: 1 for a blank image.
inline int colourCount(const RgbImage& image) {
    std::vector<bool> seen(1 << 15, false);
    int count = 0;
    for (std::size_t k = 0; k < image.rgb.size(); k += 3) {
        const int key = (image.rgb[k] >> 3) << 10 | (image.rgb[k + 1] >> 3) << 5 | (image.rgb[k + 2] >> 3);
        if (!seen[key]) seen[key] = true, ++count;
    }
    return count;
}

}  // namespace likeness::studio::test

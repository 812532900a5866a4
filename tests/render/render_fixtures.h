#pragma once
// Shared by the render tests: one off-screen context and renderer per test process, and image measures.

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/png_file.h"
#include "raycast/ray.h"
#include "render/camera.h"
#include "render/capture_scene.h"
#include "render/offscreen_context.h"
#include "render/scene_renderer.h"

namespace likeness::render::test {

// The camera's plain ray as a raycast query (the studio's picking does the same).
inline raycast::Ray castable(const ViewRay& view) {
    raycast::Ray ray;
    ray.origin = view.origin;
    ray.direction = view.direction;
    ray.tNear = view.tNear;
    ray.tFar = view.tFar;
    return ray;
}

// The process's GL context, current on the calling thread.
inline OffscreenContext& glContext() {
    static OffscreenContext context;
    context.makeCurrent();
    return context;
}

// A renderer with the source tree's shaders (constructed after, so destroyed before, the context).
inline SceneRenderer& renderer() {
    glContext();
    static SceneRenderer instance;
    return instance;
}

inline RgbImage capture(const Scene& scene, const Camera& camera, int width, int height, const FrameOptions& frame = {}) {
    CaptureOptions options;
    options.width = width;
    options.height = height;
    options.frame = frame;
    return captureScene(renderer(), scene, camera, options);
}

// Writes `image` to $LIKENESS_RENDER_TEST_OUT/<name>.png when that variable names a folder.
inline void keep(const RgbImage& image, const std::string& name) {
    const char* dir = std::getenv("LIKENESS_RENDER_TEST_OUT");
    if (dir && *dir && std::filesystem::is_directory(dir)) writePng(std::string(dir) + "/" + name + ".png", image);
}

inline std::array<int, 3> pixel(const RgbImage& image, int x, int y) {
    const std::uint8_t* p = &image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
    return {p[0], p[1], p[2]};
}

inline int channelDifference(const std::array<int, 3>& a, const std::array<int, 3>& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

// Share of pixels that differ from `other` by more than `threshold` (sum over channels).
inline double differingShare(const RgbImage& a, const RgbImage& b, int threshold = 12) {
    std::size_t count = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (channelDifference(pixel(a, x, y), pixel(b, x, y)) > threshold) ++count;
    return static_cast<double>(count) / (static_cast<double>(a.width) * a.height);
}

}  // namespace likeness::render::test

#pragma once
// One-shot off-screen rendering: a scene through a camera into an image of any size.

#include "core/png_file.h"
#include "render/camera.h"
#include "render/scene.h"
#include "render/scene_renderer.h"

namespace likeness::render {

struct CaptureOptions {
    int width = 1280, height = 800;  // pixels
    int samples = 4;                 // multisampling per pixel (lowered to what the driver offers)
    FrameOptions frame;              // how the frame is drawn (multisampling on, the whole viewport)
};

// Renders `scene` seen by `camera` (its viewport set to the image size; aim it first, e.g. with
// lookFrom and fit) into an OffscreenTarget and reads it back. Needs a current GL 3.3 core context.
RgbImage captureScene(SceneRenderer& renderer, const Scene& scene, Camera camera, const CaptureOptions& options = {});

}  // namespace likeness::render

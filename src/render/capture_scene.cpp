#include "render/capture_scene.h"

#include "render/offscreen_target.h"

namespace likeness::render {

RgbImage captureScene(SceneRenderer& renderer, const Scene& scene, Camera camera, const CaptureOptions& options) {
    OffscreenTarget target(options.width, options.height, options.samples);
    target.bind();
    camera.setViewport(options.width, options.height);
    renderer.render(scene, camera, options.frame);
    return target.read();
}

}  // namespace likeness::render

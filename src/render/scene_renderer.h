#pragma once
// Draws a Scene through a Camera into the bound framebuffer with OpenGL 3.3 core: a gradient background,
// opaque surfaces, dowels, translucent surfaces (nearest layer, blended), wireframes, control nets and
// dowel-to-face lines. Needs a current GL 3.3 core context (an OffscreenContext or the studio's window)
// for its whole life; it never creates one.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "render/camera.h"
#include "render/gpu_lines.h"
#include "render/gpu_mesh.h"
#include "render/scene.h"
#include "render/shader_directory.h"
#include "render/shader_program.h"

namespace likeness::render {

// How one frame is drawn.
struct FrameOptions {
    // Off: one sample per pixel even on a multisampled target (glDisable(GL_MULTISAMPLE)). A software
    // rasteriser (Mesa's llvmpipe) fills a 4x target about 2.5 times slower, too slow for interaction;
    // still renders keep it on.
    bool multisample = true;
    // The part of the viewport that is seen, in pixels from the bottom left (x, y, width, height); the
    // rest (what the studio's panels cover) is cleared but not drawn. Empty: the whole viewport.
    std::optional<std::array<int, 4>> visible;
};

// Whether the current GL context renders on the CPU (llvmpipe, softpipe, swrast, SWR), from GL_RENDERER.
bool softwareRasteriser();

class SceneRenderer {
  public:
    // Loads the shader pairs background, surface, wire and lines from `shaderDir`. Throws Error naming the
    // shader file with the compiler's log.
    explicit SceneRenderer(const std::string& shaderDir = shaderDirectory());
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Draws `scene` over the camera's viewport (glViewport 0, 0, width, height) of the bound framebuffer.
    // A mesh is uploaded when first seen and again when its pointer or revision changes; uploads of meshes
    // no longer in the scene are freed. Throws Error on a GL error, naming the step.
    void render(const Scene& scene, const Camera& camera, const FrameOptions& options = {});

    // Blocks until every GL command issued so far has completed (glFinish), for timing frames.
    static void finish();

    // Meshes currently held on the GPU (for tests and statistics).
    std::size_t cachedMeshCount() const { return cache_.size(); }

  private:
    struct CachedMesh {
        std::weak_ptr<const mesh::TriangleMesh> source;
        std::uint64_t revision = 0;
        GpuMesh gpu;
    };
    const GpuMesh& upload(const SceneMesh& item);

    ShaderProgram background_, surface_, depth_, wire_, lines_;
    unsigned emptyVao_ = 0;  // the background triangle has no attributes, but core GL needs a VAO bound
    std::map<const mesh::TriangleMesh*, CachedMesh> cache_;
    GpuMesh dowels_;
    GpuLines netLines_, faceLines_;
};

}  // namespace likeness::render

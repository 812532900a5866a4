// Draw order: opaque surfaces and dowels (depth write on); the background where they left the cleared depth
// (so no pixel is shaded twice for it); each translucent surface, far to near, in two passes — depth only, then colour
// with depth test LEQUAL and blending — so that only its nearest layer is blended over what lies behind (a closed head
// would otherwise stack front and back layers and hide the skull); then wireframes, control nets and dowel-to-face
// lines, depth-tested.
#include "render/scene_renderer.h"

#include <algorithm>
#include <set>
#include <string>

#include <epoxy/gl.h>

#include "core/error.h"
#include "render/dowel_glyphs.h"
#include "render/gl_error.h"

namespace likeness::render {
namespace {

glm::vec3 toGlm(const Colour& c) {
    return {c[0], c[1], c[2]};
}

// The surface shader works in linear light with gamma 2 (see shaders/surface.frag).
glm::vec3 toLinear(const Colour& c) {
    return {c[0] * c[0], c[1] * c[1], c[2] * c[2]};
}

struct MaterialParameters {
    float specular, shininess, wrap;
};

MaterialParameters parametersOf(Material material) {
    switch (material) {
        case Material::Bone:
            return {0.04f, 12.0f, 0.05f};
        case Material::Skin:
            return {0.12f, 24.0f, 0.30f};
        case Material::Plain:
            return {0.08f, 32.0f, 0.0f};
    }
    return {0.08f, 32.0f, 0.0f};
}

}  // namespace

SceneRenderer::SceneRenderer(const std::string& shaderDir)
    : background_(ShaderProgram::load(shaderDir, "background")),
      surface_(ShaderProgram::load(shaderDir, "surface")),
      depth_(ShaderProgram::load(shaderDir, "depth")),
      wire_(ShaderProgram::load(shaderDir, "wire")),
      lines_(ShaderProgram::load(shaderDir, "lines")) {
    glGenVertexArrays(1, &emptyVao_);
    checkGlError("creating the renderer");
}

SceneRenderer::~SceneRenderer() {
    glDeleteVertexArrays(1, &emptyVao_);
}

const GpuMesh& SceneRenderer::upload(const SceneMesh& item) {
    CachedMesh& entry = cache_[item.mesh.get()];
    const bool stale = entry.source.expired() || entry.source.lock() != item.mesh || entry.revision != item.revision ||
                       entry.gpu.vertexCount() == 0;
    if (stale) {
        try {
            entry.gpu.upload(*item.mesh);
        } catch (const Error& e) {
            throw Error("mesh '" + item.name + "': " + e.what());
        }
        entry.source = item.mesh;
        entry.revision = item.revision;
    }
    return entry.gpu;
}

bool softwareRasteriser() {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (!name) return false;
    const std::string renderer(name);
    for (const char* soft : {"llvmpipe", "softpipe", "swrast", "SWR", "Software Rasterizer"})
        if (renderer.find(soft) != std::string::npos) return true;
    return false;
}

void SceneRenderer::render(const Scene& scene, const Camera& camera, const FrameOptions& options) {
    glViewport(0, 0, camera.width(), camera.height());
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    if (options.multisample)
        glEnable(GL_MULTISAMPLE);
    else
        glDisable(GL_MULTISAMPLE);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (options.visible) {
        const auto& [x, y, w, h] = *options.visible;
        glEnable(GL_SCISSOR_TEST);
        glScissor(x, y, std::max(w, 0), std::max(h, 0));
    }

    // Uploads, and the cache trimmed to this scene.
    std::set<const mesh::TriangleMesh*> present;
    std::vector<std::pair<const SceneMesh*, const GpuMesh*>> opaque, translucent;
    for (const SceneMesh& item : scene.meshes) {
        if (!item.mesh || !item.visible || item.mesh->faces.empty()) continue;
        present.insert(item.mesh.get());
        const GpuMesh& gpu = upload(item);
        (item.opacity >= 1.0f ? opaque : translucent).emplace_back(&item, &gpu);
    }
    for (auto it = cache_.begin(); it != cache_.end();)
        it = present.count(it->first) ? std::next(it) : cache_.erase(it);

    const glm::mat4 view(camera.view()), projection(camera.projection());
    const glm::mat4 viewProjection(camera.projection() * camera.view());
    surface_.use();
    surface_.set("uView", view);
    surface_.set("uProjection", projection);
    surface_.set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(view))));
    surface_.set("uOrthographic", camera.orthographic());
    const auto drawSurface = [&](const SceneMesh& item, const GpuMesh& gpu) {
        const MaterialParameters p = parametersOf(item.material);
        surface_.set("uAlbedo", toLinear(item.colour.value_or(defaultColour(item.material))));
        surface_.set("uVertexColours", item.vertexColours && gpu.hasColours());
        surface_.set("uOpacity", std::clamp(item.opacity, 0.0f, 1.0f));
        surface_.set("uEdgeOpacity", item.opacity < 1.0f ? 0.8f : 0.0f);
        surface_.set("uSpecular", p.specular);
        surface_.set("uShininess", p.shininess);
        surface_.set("uWrap", p.wrap);
        gpu.draw();
    };

    // Opaque surfaces; polygon offset keeps the wireframe drawn later in front of its own surface.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glPolygonOffset(1.0f, 1.0f);
    for (const auto& [item, gpu] : opaque) {
        if (item->wireframe) glEnable(GL_POLYGON_OFFSET_FILL);
        if (item->cullBackFaces) glEnable(GL_CULL_FACE);
        drawSurface(*item, *gpu);
        glDisable(GL_CULL_FACE);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }

    // Dowels, opaque, in their residual colours.
    if (!scene.dowels.empty()) {
        dowels_.upload(dowelGlyphs(scene.dowels, scene.dowelStyle));
        const MaterialParameters p = parametersOf(Material::Plain);
        surface_.set("uVertexColours", true);
        surface_.set("uOpacity", 1.0f);
        surface_.set("uEdgeOpacity", 0.0f);
        surface_.set("uSpecular", 0.25f);
        surface_.set("uShininess", p.shininess);
        surface_.set("uWrap", p.wrap);
        dowels_.draw();
    }

    // The background where nothing opaque was drawn (depth 1, the cleared value): no shading under surfaces.
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    background_.use();
    background_.set("uTop", toGlm(scene.backgroundTop));
    background_.set("uBottom", toGlm(scene.backgroundBottom));
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    surface_.use();

    // Translucent surfaces, far to near by their centres.
    const Vec3 eye = camera.eye();
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < translucent.size(); ++i) {
        const mesh::AxisBox box = translucent[i].first->mesh->bounds();
        order.emplace_back(-(0.5 * (box.min + box.max) - eye).squaredNorm(), i);
    }
    std::sort(order.begin(), order.end());
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (const auto& [key, i] : order) {
        const auto& [item, gpu] = translucent[i];
        if (item->wireframe) glEnable(GL_POLYGON_OFFSET_FILL);
        if (item->cullBackFaces) glEnable(GL_CULL_FACE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
        depth_.use();  // the same positions as the surface shader, without its lighting
        depth_.set("uView", view);
        depth_.set("uProjection", projection);
        gpu->draw();
        surface_.use();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_FALSE);
        glDepthFunc(GL_LEQUAL);
        drawSurface(*item, *gpu);
        glDisable(GL_CULL_FACE);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);

    // Wireframes over their surfaces.
    wire_.use();
    wire_.set("uViewProjection", viewProjection);
    wire_.set("uColour", toGlm(scene.wireColour));
    glDepthFunc(GL_LEQUAL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for (const auto* list : {&opaque, &translucent})
        for (const auto& [item, gpu] : *list)
            if (item->wireframe) {
                wire_.set("uOpacity", item->opacity >= 1.0f ? 0.6f : 0.6f * item->opacity);
                gpu->draw();
            }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDepthFunc(GL_LESS);

    // Control nets and dowel-to-face lines.
    lines_.use();
    lines_.set("uViewProjection", viewProjection);
    glEnable(GL_PROGRAM_POINT_SIZE);
    for (const SceneNet& net : scene.nets) {
        if (!net.visible || net.points.empty()) continue;
        netLines_.upload(net.points, std::vector<Colour>(net.points.size(), net.colour), net.edges);
        lines_.set("uRoundPoints", false);
        netLines_.drawSegments();
        lines_.set("uRoundPoints", true);
        lines_.set("uPointSize", net.pointSizePx);
        netLines_.drawPoints();
    }
    std::vector<Vec3> ends;
    std::vector<std::array<int, 2>> segments;
    for (const SceneDowel& d : scene.dowels)
        if (d.facePoint) {
            segments.push_back({static_cast<int>(ends.size()), static_cast<int>(ends.size()) + 1});
            ends.push_back(d.tip);
            ends.push_back(*d.facePoint);
        }
    if (!segments.empty()) {
        faceLines_.upload(ends, std::vector<Colour>(ends.size(), scene.dowelStyle.faceLine), segments);
        lines_.set("uRoundPoints", false);
        faceLines_.drawSegments();
    }
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_MULTISAMPLE);
    checkGlError("drawing the scene");
}

void SceneRenderer::finish() {
    glFinish();
}

}  // namespace likeness::render

#include "studio/headless_render.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include <epoxy/gl.h>
#include <imgui.h>

#include "core/error.h"
#include "core/stopwatch.h"
#include "render/gpu_mesh.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"
#include "spline/control_net.h"
#include "document/dowel_commands.h"
#include "document/sculpt_commands.h"

namespace likeness::studio {
namespace {

// Draws one frame into `target` at its size, the UI unscaled so renders are the same on every machine.
void drawFrame(StudioWindow& window, StudioApp& app, const render::OffscreenTarget& target) {
    window.beginFrame();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(target.width()), static_cast<float>(target.height()));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);  // no pointer over a window nobody sees
    app.finishBackgroundWork();
    target.bind();
    app.frame(target.width(), target.height(), 1.0f);
    target.bind();
    window.renderImGui(target.width(), target.height());
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0 : values[values.size() / 2];
}

// One edit, timed to the end of the frame that shows it, then undone (and the view brought back).
// `undo`: undo it afterwards (and bring the view back).
BenchFigures::Edit timeEdit(StudioWindow& window, StudioApp& app, const render::OffscreenTarget& target,
                           std::unique_ptr<document::Command> command, bool undo = true) {
    BenchFigures::Edit edit;
    Stopwatch clock;
    if (!app.execute(std::move(command))) throw Error("bench: " + app.message());
    app.refreshView();
    edit.meshMs = clock.elapsedMs();
    drawFrame(window, app, target);
    glFinish();
    edit.shownMs = clock.elapsedMs();
    if (!undo) return edit;
    app.undo();
    app.refreshView();
    drawFrame(window, app, target);
    return edit;
}

}  // namespace

RgbImage renderStudioFrame(StudioWindow& window, StudioApp& app, const HeadlessFrameOptions& options) {
    render::OffscreenTarget target(options.width, options.height);
    struct Still {  // multisampled even on a software rasteriser, back to interactive frames after
        StudioApp& app;
        explicit Still(StudioApp& a) : app(a) { app.setStillFrames(true); }
        ~Still() { app.setStillFrames(false); }
    } still(app);
    for (int k = 0; k < std::max(1, options.frames); ++k) {
        app.refreshView();
        drawFrame(window, app, target);
    }
    RgbImage image = target.read();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

BenchFigures benchStudio(StudioWindow& window, StudioApp& app, int frames, const HeadlessFrameOptions& options) {
    BenchFigures figures;
    figures.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    // The interactive window's framebuffer: 4x multisampled on a GPU, one sample on a CPU rasteriser
    // (StudioWindow), frames drawn as the interactive studio draws them.
    render::OffscreenTarget target(options.width, options.height, render::softwareRasteriser() ? 1 : 4);
    for (int k = 0; k < 3; ++k) {  // warm-up: fit, upload, ImGui layout
        app.refreshView();
        drawFrame(window, app, target);
    }
    std::vector<double> times;
    for (int k = 0; k < std::max(1, frames); ++k) {
        Stopwatch clock;
        drawFrame(window, app, target);
        glFinish();
        times.push_back(clock.elapsedMs());
    }
    figures.frameMedianMs = median(times);

    document::Document& document = app.document();
    if (document.project().dowels.empty()) return figures;
    // The dowel nearest the middle of the list, moved 1 mm along the skull's surface.
    const std::size_t index = document.project().dowels.size() / 2;
    const forensic::Dowel& dowel = document.placedDowels()[index];
    const Vec3 along = dowel.direction.unitOrthogonal();
    // A drag previews with the cached set-up, as the interactive studio does while the button is held;
    // the release builds the set-up for the moved dowel.
    document.setDragPreview(true);
    const Vec3 from = dowel.position;
    if (!app.execute(document::moveDowel(index, from + 0.5 * along, 1))) throw Error("bench: " + app.message());
    app.refreshView();
    figures.dowelDrag = timeEdit(window, app, target, document::moveDowel(index, from + along, 1), false);
    {
        Stopwatch clock;
        document.setDragPreview(false);
        app.invalidateView();
        app.refreshView();
        figures.dragRelease.meshMs = clock.elapsedMs();
        drawFrame(window, app, target);
        glFinish();
        figures.dragRelease.shownMs = clock.elapsedMs();
    }
    app.undo();
    app.refreshView();
    drawFrame(window, app, target);
    const double depth = document.depths(document.project().variants.active)[index];
    figures.depthChange = timeEdit(window, app, target, document::setDowelDepth(index, depth + 1.0));
    const document::Face& face = document.activeFace();
    {
        std::vector<double> uploads;
        render::GpuMesh gpu;
        for (int k = 0; k < 5; ++k) {
            Stopwatch clock;
            gpu.upload(face.mesh);
            glFinish();
            uploads.push_back(clock.elapsedMs());
        }
        figures.faceUploadMs = median(uploads);
        figures.faceTriangles = face.mesh.faceCount();
    }
    const int level = face.surface.levelCount() - 1;
    const spline::ControlNet net = spline::controlNet(face.surface, level);
    if (!net.points.empty())
        figures.sculptDrag = timeEdit(
            window, app, target, document::moveControlPoints(level, net.logical[net.points.size() / 2], Vec3(0, 0, 1), 0, 1));
    return figures;
}

std::string formatBench(const BenchFigures& f, int width, int height) {
    char text[1400];
    std::snprintf(text, sizeof text,
                  "| measure (%dx%d, %s) | ms | target |\n"
                  "|---|---:|---:|\n"
                  "| frame (median) | %.1f | 33 |\n"
                  "| dowel drag -> refit (cached set-up) -> re-tessellate | %.1f | 16 |\n"
                  "| ... -> re-upload -> frame shown | %.1f | |\n"
                  "| drag released -> new set-up -> refit -> re-tessellate | %.1f | |\n"
                  "| ... -> re-upload -> frame shown | %.1f | |\n"
                  "| dowel depth -> refit -> re-tessellate | %.1f | 16 |\n"
                  "| ... -> re-upload -> frame shown | %.1f | |\n"
                  "| control point drag -> re-tessellate | %.1f | 16 |\n"
                  "| ... -> re-upload -> frame shown | %.1f | |\n"
                  "| the re-upload alone (face, %zu triangles) | %.2f | |\n",
                  width, height, f.renderer.c_str(), f.frameMedianMs, f.dowelDrag.meshMs, f.dowelDrag.shownMs,
                  f.dragRelease.meshMs, f.dragRelease.shownMs,
                  f.depthChange.meshMs, f.depthChange.shownMs, f.sculptDrag.meshMs, f.sculptDrag.shownMs,
                  f.faceTriangles, f.faceUploadMs);
    return text;
}

}  // namespace likeness::studio

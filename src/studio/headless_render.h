#pragma once
// The studio window rendered without showing it: the 3D view and the ImGui panels drawn into an off-screen
// target the size asked for and read back (a hidden GLFW window provides the context; under Xvfb with
// Mesa's llvmpipe no GPU is needed). For `--render`, `--bench-frames`, scripts and tests.

#include <string>

#include "core/png_file.h"
#include "studio/studio_app.h"
#include "studio/studio_window.h"

namespace likeness::studio {

struct HeadlessFrameOptions {
    int width = 1280, height = 800;  // pixels
    int frames = 3;                  // ImGui lays windows out over a few frames; the last is kept
};

// One studio frame (3D view and panels) at the given size, as an image. Long work runs to the end first.
RgbImage renderStudioFrame(StudioWindow& window, StudioApp& app, const HeadlessFrameOptions& options = {});

struct BenchFigures {
    double frameMedianMs = 0;  // a whole studio frame at the size, GL finished
    // Each edit timed twice: to the new mesh (the command, refit and re-tessellation, before any GL),
    // and to the end of the frame that shows it (re-upload and drawing included).
    struct Edit {
        double meshMs = 0, shownMs = 0;
    };
    Edit dowelDrag;    // move a dowel on the skull during a drag -> refit -> re-tessellate (-> re-upload -> frame)
    Edit dragRelease;  // the drag ends -> a new set-up for the moved dowel -> refit -> re-tessellate (-> ...)
    Edit depthChange;  // a dowel's depth -> refit (cached set-up) -> re-tessellate (-> ...)
    Edit sculptDrag;   // drag a control point -> re-apply -> re-tessellate (-> ...)
    double faceUploadMs = 0;  // the active face into a new GL buffer set, glFinish (the re-upload alone)
    std::size_t faceTriangles = 0;
    std::string renderer;      // GL_RENDERER
};

// Times `frames` frames and one of each edit (each undone afterwards). Precondition: the project is fitted
// (steps 1-2 complete). Figures in ms.
BenchFigures benchStudio(StudioWindow& window, StudioApp& app, int frames, const HeadlessFrameOptions& options = {});
// The figures as a table for the terminal and the README.
std::string formatBench(const BenchFigures& figures, int width, int height);

}  // namespace likeness::studio

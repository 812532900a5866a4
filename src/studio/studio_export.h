#pragma once
// Step 7, Export, as functions the panel and scripts share: the faces as a mesh file, the JSON report,
// a turntable of PNGs and a sheet PNG with the front and profile of every variant. Images need the
// studio's GL context (StudioApp).

#include <string>
#include <vector>

#include "core/json_file.h"
#include "core/png_file.h"
#include "render/camera.h"
#include "render/scene.h"
#include "studio/studio_app.h"

namespace likeness::studio {

// Writes by extension: .glb/.gltf a scene with the skull and every variant's face (named "face-<variant>"),
// .obj/.ply/.stl/.off the active face alone. Fits the faces that are not fitted yet. Throws Error.
void exportMesh(document::Document& document, const std::string& path);

// The case and its result in the CLI's report schema (likeness-reconstruction-report/2,
// reconstruction/reconstruction_report.h): the inputs with their digests, the method's set-up, every dowel with
// its depth (and residual) per variant, the variants' figures; plus "project", the saved form of the project.
Json studioReport(document::Document& document);

// `angles` images of the active face turning about the skull's up axis, <folder>/turntable-<k>.png,
// written one at a time so that the studio draws frames (and a progress bar) between them. The face is
// taken when the writer is made: later edits do not reach the remaining images.
class TurntableWriter {
  public:
    // Throws Error for fewer than one angle or a folder that cannot be made.
    TurntableWriter(StudioApp& app, const std::string& folder, int angles, int width, int height);
    bool done() const { return static_cast<int>(paths_.size()) == angles_; }
    int written() const { return static_cast<int>(paths_.size()); }
    int total() const { return angles_; }
    // Renders and writes the next image (precondition: !done()); throws Error when it cannot be written.
    void writeNext(StudioApp& app);
    const std::vector<std::string>& paths() const { return paths_; }

  private:
    std::string folder_;
    int angles_, width_, height_;
    render::Scene scene_;
    render::Camera camera_;
    std::vector<std::string> paths_;
};

// All of a turntable at once (scripts); returns the paths.
std::vector<std::string> writeTurntable(StudioApp& app, const std::string& folder, int angles, int width, int height);

// A sheet: one row per variant, its front and left views (each `cellWidth` x `cellHeight` pixels), drawn
// one cell at a time like the turntable; every variant through the same cameras (fitted to the last,
// usually the largest build), so the builds compare at one scale.
class SheetWriter {
  public:
    // Fits every variant not fitted yet. Throws Error when the project has no variants.
    SheetWriter(StudioApp& app, int cellWidth, int cellHeight);
    bool done() const { return next_ == total(); }
    int written() const { return next_; }
    int total() const { return 2 * static_cast<int>(scenes_.size()); }
    // Renders the next cell (precondition: !done()).
    void drawNext(StudioApp& app);
    const RgbImage& sheet() const { return sheet_; }

  private:
    std::vector<render::Scene> scenes_;  // per variant, taken (and fitted) when the writer is made
    int cellWidth_, cellHeight_, next_ = 0;
    render::Camera cameras_[2];
    RgbImage sheet_;
};

// All of a sheet at once (scripts).
RgbImage variantSheet(StudioApp& app, int cellWidth, int cellHeight);

}  // namespace likeness::studio

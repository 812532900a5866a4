#pragma once
// Step 7, Export, as functions the panel and scripts share: the faces as a mesh file, the JSON report,
// a turntable of PNGs and a sheet PNG with the front and profile of every variant. Images need the
// studio's GL context (StudioApp).

#include <string>
#include <vector>

#include "core/json_file.h"
#include "core/png_file.h"
#include "studio/studio_app.h"

namespace likeness::studio {

// Writes by extension: .glb/.gltf a scene with the skull and every variant's face (named "face-<variant>"),
// .obj/.ply/.stl/.off the active face alone. Fits the faces that are not fitted yet. Throws Error.
void exportMesh(Document& document, const std::string& path);

// The case and its result: skull, dowels (depth per variant), plan, sculpt edit counts and, per variant,
// the fit figures and the face's size. {"format": "likeness-studio-report/1", ...}
Json studioReport(Document& document);

// `angles` images of the active face turning about the skull's up axis, <folder>/turntable-<k>.png;
// returns the paths.
std::vector<std::string> writeTurntable(StudioApp& app, const std::string& folder, int angles, int width, int height);

// A sheet: one row per variant, its front and left views (each `cellWidth` x `cellHeight` pixels).
RgbImage variantSheet(StudioApp& app, int cellWidth, int cellHeight);

}  // namespace likeness::studio

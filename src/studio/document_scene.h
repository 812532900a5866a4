#pragma once
// The studio's 3D view as plain data: the skull, the active face (translucent over it), the dowels
// coloured by residual with lines to their face points, and a control net, from meshes the view keeps
// (render::SceneMesh owns them) and the document's dowels and fit. No GL here.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "render/scene.h"
#include "studio/document.h"

namespace likeness::studio {

struct ViewOptions {
    float faceOpacity = 0.55f;  // 1: opaque face; lower lets the skull show through
    bool showSkull = true, showFace = true, showDowels = true;
    bool wireframe = false;
    std::optional<int> netLevel;               // the control net of this level of the face, when shown
    std::optional<std::size_t> selectedDowel;  // drawn highlighted
    std::vector<int> selectedPoints;           // indices into the shown net's points, drawn highlighted
    bool operator==(const ViewOptions&) const = default;
};

// Meshes of the view kept between frames, so the renderer uploads them only when they change.
struct ViewMeshes {
    std::shared_ptr<const mesh::TriangleMesh> skull, face;
    std::shared_ptr<const mesh::TriangleMesh> second;  // another variant's face beside it (side by side)
    bool faceHeatMap = false;    // the face carries per-vertex heat-map colours (Compare), drawn opaque
    std::uint64_t revision = 0;  // of the faces; the skull is uploaded again only when its pointer changes
};

// The scene of `document` as the studio shows it. Reads only what the document has already derived
// (dowels, the active face's fit when `fitted`); never starts a fit.
render::Scene documentScene(const Document& document, const ViewMeshes& meshes, const ViewOptions& options,
                            bool fitted);

}  // namespace likeness::studio

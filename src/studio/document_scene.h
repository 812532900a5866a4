#pragma once
// The studio's 3D view as plain data: the skull, the active face (translucent over it), the dowels
// coloured by residual with lines to their face points, and a control net, from meshes the view keeps
// (render::SceneMesh owns them) and the document's dowels and fit. No GL here.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/scene.h"
#include "document/document.h"

namespace likeness::studio {

// How the Growth workspace colours the skull: bone, the active layer's ramp, or every vertex in the colour
// of its dominant landmark (seed 002 Figure 5).
enum class GrowthColouring { Bone, ActiveLayer, Influence };

struct ViewOptions {
    float faceOpacity = 0.55f;  // 1: opaque face; lower lets the skull show through
    bool showSkull = true, showFace = true, showDowels = true;
    bool wireframe = false;
    std::optional<int> netLevel;               // the control net of this level of the face, when shown
    std::optional<std::size_t> selectedDowel;  // drawn highlighted
    std::vector<int> selectedPoints;           // indices into the shown net's points, drawn highlighted
    // The Growth workspace (growth_scene.h) instead of the reconstruction.
    bool growth = false;
    bool growthGrown = true;     // the grown skull (off: the initial skull alone)
    bool growthOverlay = true;   // the grown skull translucent over the initial one (seed 002 Figure 4c)
    bool growthVectors = true;   // each landmark's growth vector as an arrow
    std::string growthLandmark;  // the active landmark, drawn highlighted
    bool operator==(const ViewOptions&) const = default;
};

// Meshes of the view kept between frames, so the renderer uploads them only when they change.
struct ViewMeshes {
    std::shared_ptr<const mesh::TriangleMesh> skull, face;
    bool skullClosed = false;  // mesh::isClosedOutward(*skull): drawn without back faces
    std::shared_ptr<const mesh::TriangleMesh> second;  // another variant's face beside it (side by side)
    bool faceHeatMap = false;  // the face carries per-vertex heat-map colours (Compare), drawn opaque
    // The Growth workspace: the mesh to grow and the grown mesh, each with vertex colours when
    // `initialColours` / `grownColours` (weights, interpenetration).
    std::shared_ptr<const mesh::TriangleMesh> initial, grown;
    bool initialColours = false, grownColours = false;
    std::uint64_t revision = 0;  // of the faces; the skull is uploaded again only when its pointer changes
};

// The scene of `document` as the studio shows it. Reads only what the document has already derived
// (dowels, the active face's fit when `fitted`); never starts a fit.
render::Scene documentScene(const document::Document& document, const ViewMeshes& meshes, const ViewOptions& options,
                            bool fitted);

}  // namespace likeness::studio

#pragma once
// The Growth workspace's 3D view as plain data: the grown skull, with the initial one overlapped (the grown
// one translucent over it, seed 002 Figure 4c) or alone; weight colours and interpenetrations (red) as the
// meshes carry them (the initial skull alone when the grown one is hidden); every growth landmark as a dot in its
// colour and its growth vector as an arrow from its position at the from-age to its position at the age shown. No GL
// here.

#include "document/document.h"
#include "render/scene.h"
#include "studio/document_scene.h"

namespace likeness::studio {

// The colour of the grown skull where it overlays the initial one.
inline constexpr mesh::Rgb8 kGrownOverlayColour{235, 170, 80};
// Interpenetrations on the grown skull.
inline constexpr mesh::Rgb8 kInterpenetrationColour{230, 20, 20};

// Precondition: the document's Growth workspace is started and `meshes` hold its initial and grown skulls.
render::Scene growthScene(const document::Document& document, const ViewMeshes& meshes, const ViewOptions& options);

}  // namespace likeness::studio

#pragma once
// A CPU renderer for looking at meshes without a GPU: orthographic ray casting (Embree through
// likeness::raycast) with headlight shading, several meshes in distinct colours, markers for points and
// dowels, an optional clipping half-space and see-through meshes. Used by `likeness snapshot` to check
// skulls, faces, landmarks and dowels on machines without a display.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/png_file.h"
#include "core/types.h"
#include "mesh/triangle_mesh.h"

namespace likeness::cli {

using Rgb = std::array<std::uint8_t, 3>;

// A point marker (a sphere of `radius` mm at `base`), drawn as a dowel when it has a tip: a stick from
// base to tip and a second sphere at the tip.
struct SnapshotMarker {
    Vec3 base = Vec3::Zero();
    std::optional<Vec3> tip;
    Rgb color{220, 40, 40};
};

// Removes the geometry where coordinate `axis` (0 = x, 1 = y, 2 = z) is above (`keepBelow`) or below
// `value` (mm), to look inside.
struct ClipPlane {
    int axis = 2;
    double value = 0.0;
    bool keepBelow = true;
};

struct SnapshotOptions {
    // Views, tiled left to right: front (from +Z), back, left (the subject's left, from +X), right, top,
    // bottom, oblique (front-left, 45°).
    std::vector<std::string> views{"front"};
    int tileSize = 600;         // pixels per tile side
    double markerRadius = 1.5;  // mm
    std::optional<ClipPlane> clip;
    std::vector<bool> seeThrough;  // per mesh: drawn at 40 % opacity over what lies behind it
};

// Renders `meshes` (at least one face in total) and `markers`. Throws Error for an unknown view name.
// Cost: one ray per pixel per mesh, in parallel over rows.
RgbImage renderSnapshot(const std::vector<mesh::TriangleMesh>& meshes, const std::vector<SnapshotMarker>& markers,
                        const SnapshotOptions& options);

}  // namespace likeness::cli

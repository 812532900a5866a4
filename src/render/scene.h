#pragma once
// What to draw, as plain data (habit 4): the CLI and the studio fill a Scene from their case or document,
// and SceneRenderer consumes it. No GL here. Colours are sRGB in [0, 1]; lengths in mm, scene (skull)
// coordinates.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/types.h"
#include "mesh/triangle_mesh.h"
#include "render/residual_ramp.h"

namespace likeness::render {

using Colour = Eigen::Vector3f;  // sRGB, each channel in [0, 1]

// How a surface reflects light: bone is matte warm off-white; skin a skin tone with a soft sheen and
// light wrapping round its edges; plain is a neutral matte surface in the item's colour.
enum class Material { Bone, Skin, Plain };
Colour defaultColour(Material material);

struct SceneMesh {
    std::string name;                                // for messages and lookups ("skull", "face-normal")
    std::shared_ptr<const mesh::TriangleMesh> mesh;  // normals are computed when it has none
    // Bump when the mesh changes in place; the renderer uploads a mesh again when its revision changes.
    std::uint64_t revision = 0;
    Material material = Material::Bone;
    std::optional<Colour> colour;  // default: defaultColour(material)
    bool vertexColours = false;    // use the mesh's per-vertex colours (e.g. a heat map) instead
    // Below 1 the surface is translucent: drawn after every opaque item, only its nearest layer, blended
    // over what lies behind it (the skull shows through the face).
    float opacity = 1.0f;
    bool wireframe = false;  // its triangle edges over it
    bool visible = true;
    // Drawn without back faces (half the triangles a software rasteriser has to fill). For an opaque
    // surface that is closed and oriented outward (mesh::isClosedOutward) nothing visible is lost; for
    // a translucent one oriented outward, only the inside seen through an opening (a face's neck).
    bool cullBackFaces = false;
};

// A dowel (tissue-depth marker): a stick from base to tip, a sphere on the tip, both coloured by the fit
// residual, and a line from the tip to the face point it pulls.
struct SceneDowel {
    Vec3 base = Vec3::Zero();
    Vec3 tip = Vec3::Zero();
    std::optional<double> residualMm;  // none: drawn in DowelStyle::unfitted
    std::optional<Vec3> facePoint;     // the face at the dowel's (u,v); none: no line
    bool highlighted = false;          // the selected dowel: drawn thicker
};

struct DowelStyle {
    double radiusMm = 0.5;     // stick
    double tipRadiusMm = 1.3;  // tip sphere
    ResidualRamp ramp;         // residual -> colour
    Colour unfitted{0.35f, 0.55f, 0.95f};
    Colour faceLine{0.95f, 0.95f, 0.95f};
};

// The control net of one level of a hierarchical surface: control points (mm) and the net's edges as
// index pairs into them.
struct SceneNet {
    std::vector<Vec3> points;
    std::vector<std::array<int, 2>> edges;
    Colour colour{0.95f, 0.75f, 0.20f};
    float pointSizePx = 5.0f;  // points are round dots of this diameter
    bool visible = true;
};
// A distinct colour per level of a control net (level 0 first).
Colour netColour(int level);

struct Scene {
    std::vector<SceneMesh> meshes;
    std::vector<SceneDowel> dowels;
    DowelStyle dowelStyle;
    std::vector<SceneNet> nets;
    Colour backgroundTop{0.22f, 0.24f, 0.27f};
    Colour backgroundBottom{0.09f, 0.10f, 0.11f};
    Colour wireColour{0.10f, 0.10f, 0.12f};

    // Bounds of everything visible (meshes, dowels, nets), for Camera::fit.
    mesh::AxisBox bounds() const;
};

}  // namespace likeness::render

#include "studio/growth_scene.h"

#include "document/growth_colours.h"
#include "growth/growth_landmark.h"

namespace likeness::studio {

render::Scene growthScene(const document::Document& document, const ViewMeshes& meshes, const ViewOptions& options) {
    render::Scene scene;
    const bool showGrown = meshes.grown && options.growthGrown;
    if (meshes.initial && (options.growthOverlay || !showGrown)) {
        render::SceneMesh initial;
        initial.name = "growth-initial";
        initial.mesh = meshes.initial;
        initial.revision = meshes.revision;
        initial.material = render::Material::Bone;
        initial.vertexColours = meshes.initialColours;
        initial.wireframe = options.wireframe;
        scene.meshes.push_back(std::move(initial));
    }
    if (showGrown) {
        render::SceneMesh grown;
        grown.name = "growth-grown";
        grown.mesh = meshes.grown;
        grown.revision = meshes.revision;
        grown.vertexColours = meshes.grownColours;
        grown.wireframe = options.wireframe;
        if (options.growthOverlay) {  // translucent in a second colour over the initial skull
            grown.material = render::Material::Plain;
            grown.colour = render::Colour(kGrownOverlayColour[0] / 255.0f, kGrownOverlayColour[1] / 255.0f,
                                          kGrownOverlayColour[2] / 255.0f);
            grown.opacity = 0.4f;
        } else {
            grown.material = render::Material::Bone;
        }
        scene.meshes.push_back(std::move(grown));
    }

    const project::GrowthPart& g = *document.project().growth;
    const forensic::SkullModel& model = document.growthSkull();
    const mesh::TriangleMesh& initial = model.mesh();
    for (std::size_t i = 0; i < g.landmarks.landmarks.size(); ++i) {
        const growth::GrowthLandmark& l = g.landmarks.landmarks[i];
        if (l.vertex < 0 || static_cast<std::size_t>(l.vertex) >= initial.vertexCount()) continue;
        const bool active = l.name == options.growthLandmark;
        const Vec3 from = growth::positionAt(l, g.ages.from, g.landmarks.interpolation);
        const Vec3 to = growth::positionAt(l, g.ages.to, g.landmarks.interpolation);
        // The dot sits on the grown skull (the grown mesh's vertex), 1.5 mm out along the bone's normal, so the
        // translucent overlay does not hide it.
        render::SceneNet dot;
        const std::size_t v = static_cast<std::size_t>(l.vertex);
        const Vec3 on = meshes.grown && v < meshes.grown->vertexCount() && options.growthGrown
                            ? meshes.grown->positions[v]
                            : initial.positions[v];
        dot.points = {on + 1.5 * model.stableNormal(initial.positions[v], 3.0)};
        const mesh::Rgb8 c = document::landmarkColour(i);
        dot.colour = render::Colour(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f);
        dot.pointSizePx = active ? 14.0f : 9.0f;
        scene.nets.push_back(std::move(dot));
        if (options.growthVectors && (to - from).norm() > 1e-9) {
            render::SceneDowel arrow;
            arrow.base = from;
            arrow.tip = to;
            arrow.highlighted = active;
            scene.dowels.push_back(arrow);
        }
    }
    scene.dowelStyle.radiusMm = 0.7;
    scene.dowelStyle.tipRadiusMm = 1.8;
    scene.dowelStyle.unfitted = render::Colour(0.25f, 0.85f, 0.95f);
    return scene;
}

}  // namespace likeness::studio

#include "studio/document_scene.h"

#include "spline/control_net.h"

namespace likeness::studio {

render::Scene documentScene(const document::Document& document, const ViewMeshes& meshes, const ViewOptions& options,
                            bool fitted) {
    render::Scene scene;
    if (meshes.skull && options.showSkull) {
        render::SceneMesh skull;
        skull.name = "skull";
        skull.mesh = meshes.skull;
        skull.material = render::Material::Bone;
        skull.wireframe = options.wireframe;
        skull.cullBackFaces = meshes.skullClosed;
        scene.meshes.push_back(std::move(skull));
    }
    if (meshes.face && options.showFace) {
        render::SceneMesh face;
        face.name = "face";
        face.mesh = meshes.face;
        face.revision = meshes.revision;
        face.material = render::Material::Skin;
        face.vertexColours = meshes.faceHeatMap;
        face.opacity = meshes.faceHeatMap ? 1.0f : options.faceOpacity;
        face.wireframe = options.wireframe;
        // A tessellated head is consistently oriented by construction; outward when it encloses a positive
        // volume (open at the neck, the sign still holds).
        face.cullBackFaces = meshes.face->signedVolume() > 0.0;
        scene.meshes.push_back(face);
        if (meshes.second) {
            face.name = "face-beside";
            face.mesh = meshes.second;
            face.vertexColours = false;
            face.cullBackFaces = meshes.second->signedVolume() > 0.0;
            scene.meshes.push_back(std::move(face));
        }
    }
    const document::Face* face = fitted ? &document.activeFace() : nullptr;
    if (options.showDowels && document.project().skull) {
        const std::vector<forensic::Dowel>& dowels = document.placedDowels();
        const std::vector<double> depths = document.project().variants.active.empty()
                                               ? std::vector<double>()
                                               : document.depths(document.project().variants.active);
        const bool hspline =
            document.project().plan.method == methods::Method::HSpline;  // the others have no (u,v) per dowel
        const std::vector<Vec2>* uvs = face && hspline ? &document.reconstructor().parameters() : nullptr;
        for (std::size_t i = 0; i < dowels.size(); ++i) {
            render::SceneDowel d;
            d.base = dowels[i].position;
            const double depth = i < depths.size() ? depths[i] : dowels[i].depthMm.value_or(0.0);
            d.tip = dowels[i].position + depth * dowels[i].direction;
            if (face && i < face->fitted.fit.residuals.size()) d.residualMm = face->fitted.fit.residuals[i].distance;
            if (face && uvs && i < uvs->size())
                d.facePoint = face->surface.evaluate((*uvs)[i].x(), (*uvs)[i].y()).position;
            d.highlighted = options.selectedDowel == i;
            scene.dowels.push_back(d);
        }
    }
    if (face && options.netLevel && *options.netLevel < face->surface.levelCount()) {
        const spline::ControlNet net = spline::controlNet(face->surface, *options.netLevel);
        render::SceneNet shown;
        shown.points = net.points;
        shown.edges = net.edges;
        shown.colour = render::netColour(*options.netLevel);
        scene.nets.push_back(std::move(shown));
        if (!options.selectedPoints.empty()) {
            render::SceneNet selected;
            for (int k : options.selectedPoints)
                if (k >= 0 && k < static_cast<int>(net.points.size())) selected.points.push_back(net.points[k]);
            selected.colour = render::Colour(1.0f, 0.25f, 0.2f);
            selected.pointSizePx = 10.0f;
            scene.nets.push_back(std::move(selected));
        }
    }
    return scene;
}

}  // namespace likeness::studio

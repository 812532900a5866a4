#include "studio/studio_export.h"

#include <filesystem>

#include "core/error.h"
#include "core/json_file.h"
#include "mesh/gltf_writer.h"
#include "mesh/mesh_writer.h"
#include "studio/project_file.h"

namespace likeness::studio {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The skull and one face, as the sheet shows them: no dowels, the face opaque.
render::Scene faceScene(Document& document, const std::string& variant) {
    render::Scene scene;
    render::SceneMesh face;
    face.name = "face-" + variant;
    face.mesh = std::make_shared<const mesh::TriangleMesh>(document.face(variant).mesh);
    face.material = render::Material::Skin;
    scene.meshes.push_back(std::move(face));
    return scene;
}

}  // namespace

void exportMesh(Document& document, const std::string& path) {
    const std::string ext = lower(fs::path(path).extension().string());
    if (ext == ".glb" || ext == ".gltf") {
        std::vector<mesh::NamedMesh> scene;
        scene.push_back({"skull", document.skull().mesh()});
        for (const VariantChoice& v : document.project().variants.variants)
            scene.push_back({"face-" + v.name, document.face(v.name).mesh});
        mesh::writeGltfScene(path, scene);
        return;
    }
    mesh::writeMesh(path, document.activeFace().mesh);
}

Json studioReport(Document& document) {
    const Project& p = document.project();
    Json report;
    report["format"] = "likeness-studio-report/1";
    report["project"] =
        projectToJson(p, document.path().empty() ? fs::current_path().string() : projectFolder(document.path()));
    Json variants = Json::array();
    for (const VariantChoice& v : p.variants.variants) {
        const Face& face = document.face(v.name);
        Json entry;
        entry["name"] = v.name;
        entry["table"] = v.table;
        entry["depths_mm"] = face.fitted.depths;
        entry["fit"] = {{"max_residual_mm", face.fitted.fit.maxResidual},
                        {"mean_residual_mm", face.fitted.fit.meanResidual},
                        {"max_normal_angle_deg", face.fitted.fit.maxNormalAngleDeg},
                        {"iterations", face.fitted.fit.iterations},
                        {"converged", face.fitted.fit.converged}};
        entry["face"] = {{"vertices", face.mesh.vertexCount()}, {"triangles", face.mesh.faceCount()}};
        variants.push_back(entry);
    }
    report["variants"] = variants;
    return report;
}

std::vector<std::string> writeTurntable(StudioApp& app, const std::string& folder, int angles, int width, int height) {
    if (angles < 1) throw Error("turntable: " + std::to_string(angles) + " angles (need at least 1)");
    fs::create_directories(folder);
    Document& document = app.document();
    const render::Scene scene = faceScene(document, document.project().variants.active);
    render::Camera camera;
    camera.setViewport(width, height);
    camera.lookFrom(render::StandardView::Front, app.anatomicalFrame());
    camera.fit(scene.bounds(), 1.1);
    std::vector<std::string> paths;
    for (int k = 0; k < angles; ++k) {
        const std::string path = (fs::path(folder) / ("turntable-" + std::to_string(k) + ".png")).string();
        writePng(path, app.renderScene(scene, camera, width, height));
        paths.push_back(path);
        camera.orbit(360.0 / angles, 0);
    }
    return paths;
}

RgbImage variantSheet(StudioApp& app, int cellWidth, int cellHeight) {
    Document& document = app.document();
    const std::vector<VariantChoice>& variants = document.project().variants.variants;
    if (variants.empty()) throw Error("sheet: the project has no variants (step 5)");
    RgbImage sheet;
    sheet.width = 2 * cellWidth;
    sheet.height = static_cast<int>(variants.size()) * cellHeight;
    sheet.rgb.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 3, 0);
    // Every variant through the same cameras (fitted to the last, usually the largest build), so the builds
    // compare at one scale.
    render::Camera cameras[2];
    const render::StandardView views[2] = {render::StandardView::Front, render::StandardView::Left};
    for (std::size_t row = 0; row < variants.size(); ++row) {
        const render::Scene scene = faceScene(document, variants[row].name);
        for (int col = 0; col < 2; ++col) {
            if (row == 0) {
                cameras[col].setViewport(cellWidth, cellHeight);
                cameras[col].lookFrom(views[col], app.anatomicalFrame());
                cameras[col].fit(faceScene(document, variants.back().name).bounds(), 1.1);
            }
            const RgbImage cell = app.renderScene(scene, cameras[col], cellWidth, cellHeight);
            for (int y = 0; y < cellHeight; ++y)
                std::copy_n(
                    &cell.rgb[static_cast<std::size_t>(y) * cellWidth * 3], cellWidth * 3,
                    &sheet.rgb[((row * cellHeight + y) * static_cast<std::size_t>(sheet.width) + col * cellWidth) * 3]);
        }
    }
    return sheet;
}

}  // namespace likeness::studio

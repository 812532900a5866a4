#include "studio/studio_export.h"

#include <filesystem>

#include "core/error.h"
#include "core/json_file.h"
#include "mesh/gltf_writer.h"
#include "mesh/mesh_writer.h"
#include "project/project_file.h"
#include "reconstruction/reconstruction_report.h"

namespace likeness::studio {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The skull and one face, as the sheet shows them: no dowels, the face opaque.
render::Scene faceScene(document::Document& document, const std::string& variant) {
    render::Scene scene;
    render::SceneMesh face;
    face.name = "face-" + variant;
    face.mesh = std::make_shared<const mesh::TriangleMesh>(document.face(variant).mesh);
    face.material = render::Material::Skin;
    scene.meshes.push_back(std::move(face));
    return scene;
}

}  // namespace

void exportMesh(document::Document& document, const std::string& path) {
    const std::string ext = lower(fs::path(path).extension().string());
    if (ext == ".glb" || ext == ".gltf") {
        std::vector<mesh::NamedMesh> scene;
        scene.push_back({"skull", document.skull().mesh()});
        for (const project::VariantChoice& v : document.project().variants.variants)
            scene.push_back({"face-" + v.name, document.face(v.name).mesh});
        mesh::writeGltfScene(path, scene);
        return;
    }
    mesh::writeMesh(path, document.activeFace().mesh);
}

Json studioReport(document::Document& document) {
    const project::Project& p = document.project();
    const reconstruction::Case c = document.reconstructionCase();
    methods::ReconstructionMethod& method = document.method();
    std::vector<methods::MethodFace> faces;
    for (const project::VariantChoice& v : p.variants.variants) faces.push_back(document.methodFace(v.name));
    Json report = reconstruction::reconstructionReport(c, method, faces);
    report["project"] =
        project::projectToJson(p, document.path().empty() ? fs::current_path().string() : project::projectFolder(document.path()));
    return report;
}

TurntableWriter::TurntableWriter(StudioApp& app, const std::string& folder, int angles, int width, int height)
    : folder_(folder), angles_(angles), width_(width), height_(height) {
    if (angles < 1) throw Error("turntable: " + std::to_string(angles) + " angles (need at least 1)");
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw Error("turntable: " + folder + ": " + ec.message());
    document::Document& document = app.document();
    scene_ = faceScene(document, document.project().variants.active);
    camera_.setViewport(width, height);
    camera_.lookFrom(render::StandardView::Front, app.anatomicalFrame());
    camera_.fit(scene_.bounds(), 1.1);
}

void TurntableWriter::writeNext(StudioApp& app) {
    const int k = written();
    const std::string path = (fs::path(folder_) / ("turntable-" + std::to_string(k) + ".png")).string();
    writePng(path, app.renderScene(scene_, camera_, width_, height_));
    paths_.push_back(path);
    camera_.orbit(360.0 / angles_, 0);
}

std::vector<std::string> writeTurntable(StudioApp& app, const std::string& folder, int angles, int width, int height) {
    TurntableWriter writer(app, folder, angles, width, height);
    while (!writer.done()) writer.writeNext(app);
    return writer.paths();
}

SheetWriter::SheetWriter(StudioApp& app, int cellWidth, int cellHeight) : cellWidth_(cellWidth), cellHeight_(cellHeight) {
    document::Document& document = app.document();
    for (const project::VariantChoice& v : document.project().variants.variants) scenes_.push_back(faceScene(document, v.name));
    if (scenes_.empty()) throw Error("sheet: the project has no variants (step 5)");
    sheet_.width = 2 * cellWidth;
    sheet_.height = static_cast<int>(scenes_.size()) * cellHeight;
    sheet_.rgb.assign(static_cast<std::size_t>(sheet_.width) * sheet_.height * 3, 0);
    const render::StandardView views[2] = {render::StandardView::Front, render::StandardView::Left};
    for (int col = 0; col < 2; ++col) {
        cameras_[col].setViewport(cellWidth, cellHeight);
        cameras_[col].lookFrom(views[col], app.anatomicalFrame());
        cameras_[col].fit(scenes_.back().bounds(), 1.1);
    }
}

void SheetWriter::drawNext(StudioApp& app) {
    const std::size_t row = static_cast<std::size_t>(next_ / 2);
    const int col = next_ % 2;
    const RgbImage cell = app.renderScene(scenes_[row], cameras_[col], cellWidth_, cellHeight_);
    for (int y = 0; y < cellHeight_; ++y)
        std::copy_n(&cell.rgb[static_cast<std::size_t>(y) * cellWidth_ * 3], cellWidth_ * 3,
                    &sheet_.rgb[((row * cellHeight_ + y) * static_cast<std::size_t>(sheet_.width) + col * cellWidth_) * 3]);
    ++next_;
}

RgbImage variantSheet(StudioApp& app, int cellWidth, int cellHeight) {
    SheetWriter writer(app, cellWidth, cellHeight);
    while (!writer.done()) writer.drawNext(app);
    return writer.sheet();
}

}  // namespace likeness::studio

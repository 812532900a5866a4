// Step 1, Skull: a skull mesh with its units, or a CT segmented at a bone threshold (a live preview of the
// iso-surface while the threshold is chosen, the segmentation off the UI thread), and the orientation.
#include <filesystem>
#include <memory>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/error.h"
#include "document/case_commands.h"
#include "mesh/mesh_writer.h"
#include "studio/step_panels.h"
#include "volume/extract_isosurface.h"
#include "volume/read_volume.h"
#include "volume/tissue_surface.h"

namespace likeness::studio {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUnits[] = {"mm", "cm", "m", "inch"};
constexpr double kUnitScale[] = {1.0, 10.0, 1000.0, 25.4};

void vectorInput(const char* label, float (&v)[3]) {
    ImGui::InputFloat3(label, v, "%.3f");
}

}  // namespace

void StepPanels::drawSkull(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    const project::Project& p = document.project();
    if (p.skull) {
        ImGui::TextWrapped("Skull: %s (x%.3g to mm)", fs::path(p.skull->mesh.path).filename().c_str(),
                           p.skull->mesh.scale);
        if (p.skull->ct)
            ImGui::TextWrapped("Segmented from %s at %.0f", p.skull->ct->volume.c_str(), p.skull->ct->boneThreshold);
    } else {
        ImGui::TextWrapped("Open the skull: a mesh (PLY, OBJ, STL, OFF, glTF) or a CT volume.");
    }
    if (ImGui::CollapsingHeader("Mesh", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::InputTextWithHint("File##mesh", "skull.ply", &s.meshPath);
        ImGui::Combo("Units", &s.unitIndex, kUnits, IM_ARRAYSIZE(kUnits));
        if (ImGui::Button("Load mesh")) {
            project::SkullSource source;
            source.mesh = {s.meshPath, kUnitScale[s.unitIndex]};
            app.execute(document::loadSkull(source));
        }
    }
    if (ImGui::CollapsingHeader("CT volume")) {
        ImGui::InputTextWithHint("Volume", "DICOM folder, .nrrd, .mhd, .inr", &s.ctPath);
        ImGui::SliderFloat("Bone threshold", &s.boneThreshold, -500.0f, 2000.0f, "%.0f");
        BackgroundJob& work = job(app);
        if (ImGui::Button("Preview") && !work.running()) {
            const std::string path = s.ctPath;
            const double level = s.boneThreshold;
            StudioApp::PanelState* st = &s;
            s.previewThreshold = s.boneThreshold;
            work.start("CT preview", [path, level, st](const BackgroundJob::Progress& progress) {
                progress(0.1, "reading " + path);
                const volume::Volume ct = volume::readVolume(path);
                progress(0.6, "iso-surface at " + std::to_string(static_cast<int>(level)));
                volume::IsosurfaceOptions iso;
                iso.isoValue = level;
                st->ctPreview = std::make_shared<const mesh::TriangleMesh>(volume::extractIsosurface(ct, iso));
            });
        }
        ImGui::SameLine();
        if (ImGui::Button("Segment") && !work.running()) {
            const std::string path = s.ctPath;
            const double level = s.boneThreshold;
            const fs::path folder =
                document.path().empty() ? fs::current_path() : fs::path(document.path()).parent_path();
            const std::string out = (folder / (fs::path(path).stem().string() + "-bone.ply")).string();
            StudioApp::PanelState* st = &s;
            work.start("Segmenting the skull", [path, level, out, st](const BackgroundJob::Progress& progress) {
                progress(0.05, "reading " + path);
                const volume::Volume ct = volume::readVolume(path);
                progress(0.3, "thresholding, cleaning and extracting the bone");
                volume::TissueSurfaceOptions options;
                options.threshold = level;
                const volume::TissueSurface bone = volume::extractBoneSurface(ct, options);
                progress(0.9, "writing " + out);
                mesh::writeMesh(out, bone.mesh);
                st->segmentedMesh = out;
            });
        }
        if (!work.running() && s.ctPreview)
            ImGui::Text("Preview at %.0f: %zu triangles", s.previewThreshold, s.ctPreview->faceCount());
        if (!s.segmentedMesh.empty() && !work.running()) {
            project::SkullSource source;
            source.mesh = {s.segmentedMesh, 1.0};
            source.ct = project::CtSource{s.ctPath, s.boneThreshold, std::nullopt};
            s.segmentedMesh.clear();
            s.ctPreview.reset();
            app.execute(document::loadSkull(source));
        }
    }
    if (p.skull && ImGui::CollapsingHeader("Orientation", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (p.orientation)
            ImGui::Text("Front (%.2f %.2f %.2f)  up (%.2f %.2f %.2f)", p.orientation->front.x(),
                        p.orientation->front.y(), p.orientation->front.z(), p.orientation->up.x(),
                        p.orientation->up.y(), p.orientation->up.z());
        else
            ImGui::TextDisabled("Not oriented yet");
        if (ImGui::Button("From the landmarks")) {
            if (const std::optional<project::SkullOrientation> o = document::orientationFromLandmarks(document))
                app.execute(document::orientSkull(o->front, o->up));
            else
                message(app, "Place nasion, the orbits and the chin first (step 2) to orient from the landmarks", true);
        }
        vectorInput("Front", s.front);
        vectorInput("Up", s.up);
        if (ImGui::Button("Orient by hand"))
            app.execute(
                document::orientSkull(Vec3(s.front[0], s.front[1], s.front[2]), Vec3(s.up[0], s.up[1], s.up[2])));
    }
    doneButton(app, 1, p.skull ? "" : "Load a skull first");
}

}  // namespace likeness::studio

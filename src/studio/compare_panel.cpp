// Step 6, Compare: a ground-truth skin (e.g. from the same CT), the heat map of its distance to the face
// painted on it with a colour bar, and the `likeness eval` figures.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/error.h"
#include "evaluation/evaluation.h"
#include "evaluation/face_region.h"
#include "evaluation/heatmap.h"
#include "raycast/ray_scene.h"
#include "document/case_commands.h"
#include "studio/step_panels.h"

namespace likeness::studio {
namespace {

// The heat map's colours from -clamp (blue, face inside) through 0 (white) to +clamp (red, face outside).
void colourBar(double clampMm) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x, height = ImGui::GetTextLineHeight();
    constexpr int kSteps = 64;
    for (int k = 0; k < kSteps; ++k) {
        const double d = clampMm * (2.0 * (k + 0.5) / kSteps - 1.0);
        const mesh::Rgb8 c = evaluation::heatmapColor(d, clampMm);
        draw->AddRectFilled(ImVec2(origin.x + width * k / kSteps, origin.y),
                            ImVec2(origin.x + width * (k + 1) / kSteps + 1, origin.y + height),
                            IM_COL32(c[0], c[1], c[2], 255));
    }
    ImGui::Dummy(ImVec2(width, height));
    ImGui::Text("-%.0f mm (inside)", clampMm);
    ImGui::SameLine(width * 0.47f);
    ImGui::Text("0");
    ImGui::SameLine(width - ImGui::CalcTextSize("+5 mm (outside)").x);
    ImGui::Text("+%.0f mm (outside)", clampMm);
}

void statisticsRow(const char* name, const evaluation::DistanceStatistics& d) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    for (double v : {d.meanAbsolute, d.rms, d.p95, d.max, 100 * d.within2_5mm}) {
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", v);
    }
}

}  // namespace

void StepPanels::drawCompare(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    const project::Project& p = document.project();
    ImGui::InputTextWithHint("True skin", "skin.ply", &s.truthPath);
    ImGui::InputFloat("Units to mm", &s.truthScale, 0, 0, "%.3f");
    if (ImGui::Button("Load")) app.execute(document::setGroundTruth(project::MeshSource{s.truthPath, s.truthScale}));
    if (p.truth) {
        ImGui::SameLine();
        if (ImGui::Button("Clear")) app.execute(document::setGroundTruth(std::nullopt));
        ImGui::TextWrapped("Truth: %s", p.truth->path.c_str());
    }
    if (p.truth && faceShown(app)) {
        // Both surfaces' outer parts, the distances both ways and the heat map take seconds on a real skin:
        // they are computed on the background thread whenever the document changed (the panel shows the
        // job's progress meanwhile), and the view then shows the painted skin.
        // The saved form is read only when the view was refreshed (the document changed), not every frame.
        const std::string key = s.compareRevision != meshes(app).revision ? document.savedForm() : s.compareKey;
        s.compareRevision = meshes(app).revision;
        if (s.compareKey != key) {
            s.compareKey = key;
            auto comparison = std::make_shared<StudioApp::PanelState::Comparison>();
            s.comparison = comparison;
            document::Document* doc = &document;
            app.job_.start("Comparing the face with the true skin", [doc, comparison](const BackgroundJob::Progress& progress) {
                progress(0.1, "the outer surfaces and the distances both ways");
                const mesh::TriangleMesh& face = doc->activeFace().mesh;
                // The face region of the dowels, as `likeness eval` uses; everything without its landmarks.
                std::vector<evaluation::FaceLandmark> landmarks;
                for (const forensic::Dowel& d : doc->placedDowels())
                    if (!d.name.empty()) landmarks.push_back({d.name, d.position});
                std::optional<evaluation::FaceRegion> region;
                try {
                    region.emplace(landmarks, evaluation::FaceRegionOptions{}, "the project's dowels");
                } catch (const Error&) {
                    region.reset();
                }
                comparison->faceRegion = region.has_value();
                comparison->evaluation =
                    evaluation::evaluateReconstruction(face, doc->truthMesh(), region ? &*region : nullptr);
                progress(0.7, "the heat map");
                const raycast::RayScene reconstruction(face);
                comparison->heatMap = std::make_shared<const mesh::TriangleMesh>(
                    evaluation::heatmapMesh(doc->truthMesh(), reconstruction, nullptr));
            });
            if (!app.interactive_) app.finishBackgroundWork();
            app.invalidateView();
        }
        if (s.comparison && s.comparison->evaluation) {
            section(s.comparison->faceRegion ? "Distance, truth to face (face region of the dowels)"
                                             : "Distance, truth to face (everything: the dowels lack the face region's landmarks)");
            colourBar(evaluation::HeatmapOptions().clampMm);
            if (ImGui::BeginTable("eval", 6, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
                for (const char* h : {"mm", "mean", "rms", "p95", "max", "%<2.5"}) ImGui::TableSetupColumn(h);
                ImGui::TableHeadersRow();
                const evaluation::RegionEvaluation& r = s.comparison->evaluation->regions.front();
                statisticsRow("truth>face", r.truthToReconstruction);
                statisticsRow("face>truth", r.reconstructionToTruth);
                ImGui::EndTable();
            }
            ImGui::Text("Symmetric mean %.2f mm", s.comparison->evaluation->regions.front().symmetricMean);
        }
    } else if (!p.truth) {
        ImGui::TextDisabled("No ground truth: this step is optional.");
    }
    doneButton(app, 6, "");
}

}  // namespace likeness::studio

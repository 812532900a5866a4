// Step 6, Compare: a ground-truth skin (e.g. from the same CT), the heat map of its distance to the face
// painted on it with a colour bar, and the `likeness eval` figures.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "forensic/heatmap.h"
#include "studio/case_commands.h"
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
        const mesh::Rgb8 c = forensic::heatmapColor(d, clampMm);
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

void statisticsRow(const char* name, const forensic::DistanceStatistics& d) {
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
    Document& document = app.document();
    const Project& p = document.project();
    ImGui::InputTextWithHint("True skin", "skin.ply", &s.truthPath);
    ImGui::InputFloat("Units to mm", &s.truthScale, 0, 0, "%.3f");
    if (ImGui::Button("Load")) app.execute(setGroundTruth(MeshSource{s.truthPath, s.truthScale}));
    if (p.truth) {
        ImGui::SameLine();
        if (ImGui::Button("Clear")) app.execute(setGroundTruth(std::nullopt));
        ImGui::TextWrapped("Truth: %s", p.truth->path.c_str());
    }
    if (p.truth && faceShown(app)) {
        section("Distance, truth to face");
        colourBar(forensic::HeatmapOptions().clampMm);
        if (!s.evaluation || s.evaluationRevision != meshes(app).revision) {
            s.evaluation = forensic::evaluateReconstruction(document.activeFace().mesh, document.truthMesh(), nullptr);
            s.evaluationRevision = meshes(app).revision;
        }
        if (ImGui::BeginTable("eval", 6, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            for (const char* h : {"mm", "mean", "rms", "p95", "max", "%<2.5"}) ImGui::TableSetupColumn(h);
            ImGui::TableHeadersRow();
            const forensic::RegionEvaluation& r = s.evaluation->regions.front();
            statisticsRow("truth>face", r.truthToReconstruction);
            statisticsRow("face>truth", r.reconstructionToTruth);
            ImGui::EndTable();
        }
        ImGui::Text("Symmetric mean %.2f mm", s.evaluation->regions.front().symmetricMean);
    } else if (!p.truth) {
        ImGui::TextDisabled("No ground truth: this step is optional.");
    }
    doneButton(app, 6, "");
}

}  // namespace likeness::studio

#include "studio/step_panels.h"

#include <filesystem>

#include <imgui.h>

#include "core/error.h"
#include "evaluation/heatmap.h"
#include "raycast/ray_scene.h"
#include "document/case_commands.h"

namespace likeness::studio {

namespace fs = std::filesystem;

std::unique_ptr<StudioApp::PanelState> StepPanels::makeState() {
    return std::make_unique<StudioApp::PanelState>();
}

void StepPanels::draw(StudioApp& app, int step) {
    if (step != 4) {
        app.viewOptions().netLevel.reset();
        app.viewOptions().selectedPoints.clear();
    }
    if (step != 2) app.viewOptions().selectedDowel.reset();
    if (app.growthWorkspace()) {
        app.viewOptions().netLevel.reset();
        app.viewOptions().selectedDowel.reset();
        drawGrowth(app);
        return;
    }
    switch (step) {
        case 1:
            drawSkull(app);
            break;
        case 2:
            drawDowels(app);
            break;
        case 3:
            drawFit(app);
            break;
        case 4:
            drawSculpt(app);
            break;
        case 5:
            drawVariants(app);
            break;
        case 6:
            drawCompare(app);
            break;
        case 7:
            drawExport(app);
            break;
        default:
            break;
    }
    section("View");
    ViewOptions& view = app.viewOptions();
    ImGui::Checkbox("Skull", &view.showSkull);
    ImGui::SameLine();
    ImGui::Checkbox("Face", &view.showFace);
    ImGui::SameLine();
    ImGui::Checkbox("Dowels", &view.showDowels);
    ImGui::SameLine();
    ImGui::Checkbox("Wireframe", &view.wireframe);
    ImGui::SliderFloat("Face opacity", &view.faceOpacity, 0.1f, 1.0f, "%.2f");
    viewButtons(app);
}

void StepPanels::viewButtons(StudioApp& app) {
    for (render::StandardView v : {render::StandardView::Front, render::StandardView::Left, render::StandardView::Right,
                                   render::StandardView::ThreeQuarter, render::StandardView::Top}) {
        if (ImGui::Button(std::string(render::standardViewName(v)).c_str())) app.lookFrom(v);
        ImGui::SameLine();
    }
    bool ortho = app.camera().orthographic();
    if (ImGui::Checkbox("Ortho", &ortho)) app.camera().setOrthographic(ortho);
}

void StepPanels::doneButton(StudioApp& app, int step, const std::string& why) {
    ImGui::Separator();
    ImGui::BeginDisabled(!why.empty());
    const std::string label = step < project::kStepCount ? "Done: go to " + std::string(project::stepName(step + 1)) : "Done";
    if (ImGui::Button(label.c_str(), ImVec2(-1, 0))) app.goToStep(std::min(step + 1, project::kStepCount), true);
    ImGui::EndDisabled();
    if (!why.empty()) ImGui::TextDisabled("%s", why.c_str());
}

void StepPanels::section(const char* title) {
    ImGui::Spacing();
    ImGui::Separator();
    ImGui::TextDisabled("%s", title);
}

void StepPanels::viewMouse(StudioApp& app, const Vec2& pixel) {
    if (app.growthWorkspace()) {
        growthMouse(app, pixel);
        return;
    }
    switch (app.document().project().steps.current) {
        case 2:
            dowelsMouse(app, pixel);
            break;
        case 3:
            fitMouse(app, pixel);
            break;
        case 4:
            sculptMouse(app, pixel);
            break;
        default:
            break;
    }
}

std::shared_ptr<const mesh::TriangleMesh> StepPanels::faceMesh(StudioApp& app, bool& heatMap) {
    document::Document& document = app.document();
    const document::Face& face = document.activeFace();
    heatMap = false;
    const StudioApp::PanelState& s = state(app);
    if (document.project().steps.current == 6 && document.project().truth && s.comparison &&
        s.comparison->heatMap && s.compareKey == document.savedForm()) {
        // Compare: the true skin painted with its distance to the face (red: face outside, blue: inside),
        // as the Compare panel's job made it for the document as it is.
        heatMap = true;
        return s.comparison->heatMap;
    }
    return std::make_shared<const mesh::TriangleMesh>(face.mesh);
}

std::shared_ptr<const mesh::TriangleMesh> StepPanels::secondFace(StudioApp& app) {
    const StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    if (!s.sideBySide || s.other.empty() || s.other == document.project().variants.active) return nullptr;
    bool known = false;
    for (const project::VariantChoice& v : document.project().variants.variants) known = known || v.name == s.other;
    if (!known) return nullptr;
    // Beside the active face, towards the subject's right: one head width and a margin.
    const document::Face& active = document.activeFace();
    mesh::TriangleMesh beside = document.face(s.other).mesh;
    const mesh::AxisBox box = active.mesh.bounds();
    Vec3 left = Vec3::UnitX();
    if (const auto& o = document.project().orientation) left = o->up.cross(o->front).normalized();
    const double width = std::abs((box.max - box.min).dot(left));
    for (Vec3& p : beside.positions) p -= 1.15 * width * left;
    return std::make_shared<const mesh::TriangleMesh>(std::move(beside));
}

void StepPanels::renderCurrentView(StudioApp& app) {
    document::Document& document = app.document();
    const project::ExportSettings& e = document.project().exports;
    const fs::path folder = document.path().empty() ? fs::current_path() : fs::path(document.path()).parent_path();
    const std::string path =
        (folder / ("render-step" + std::to_string(document.project().steps.current) + ".png")).string();
    try {
        writePng(path, app.renderView(e.imageWidth, e.imageHeight));
        message(app, "Rendered " + path, false);
    } catch (const Error& err) {
        message(app, err.what(), true);
    }
}

}  // namespace likeness::studio

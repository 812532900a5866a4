// Step 3, Fit: the fit plan (levels in order with the share of the displacement each takes, data sets bound
// to levels, tangent fitting, extra dowels), refitted on every change; the per-dowel residuals listed and
// coloured as the dowels are in the view.
#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include <imgui.h>

#include "methods/reconstructor.h"
#include "studio/pick_ray.h"
#include "raycast/ray_scene.h"
#include "document/case_commands.h"
#include "studio/step_panels.h"

namespace likeness::studio {

void StepPanels::drawFit(StudioApp& app) {
    document::Document& document = app.document();
    const project::Project& p = document.project();
    const int levels = document.templateHead().surface.levelCount();
    project::PlanSpec plan = p.plan;
    if (plan.steps.empty()) plan.steps = methods::defaultPlan(levels).steps;
    bool changed = false;
    section("Method");
    {
        // The same dowels, tables and variants through any of the three seeds' methods.
        static const char* const kLabels[] = {"H-spline template fitted through the tips (seed 002)",
                                              "Template-free network projected onto the skull (seed 000)",
                                              "Cylinder projected onto the skull (seed 001)"};
        static_assert(std::size(kLabels) == methods::kMethods.size());
        for (std::size_t m = 0; m < methods::kMethods.size(); ++m) {
            const methods::Method method = methods::kMethods[m];
            if (ImGui::RadioButton(kLabels[m], plan.method == method) && plan.method != method) {
                project::PlanSpec next = p.plan;
                next.method = method;
                app.execute(document::setPlan(next));
            }
        }
    }
    if (plan.method != methods::Method::HSpline) {
        ImGui::TextWrapped("The plan below belongs to the H-spline method; the %s method takes the dowels and "
                           "depths as they are.", methods::methodName(plan.method));
        if (faceShown(app)) {
            const document::Face& face = document.activeFace();
            ImGui::Text("%zu vertices, %zu triangles, made in %.1f ms", face.mesh.vertexCount(), face.mesh.faceCount(),
                        face.fitted.fitMs);
            if (face.holesFilled >= 0)
                ImGui::Text("Grid vertices filled: %d where rays missed, %d inside outlines", face.holesFilled,
                            face.outlineFilled);
        }
        if (plan.method == methods::Method::Cylinder) {
            StudioApp::PanelState& s = state(app);
            section("Outlines (holes the rays should not follow)");
            ImGui::TextWrapped("Where the skull is missing or too thin (temples, cheeks), outline the region on the "
                               "skull: its grid vertices are filled from the rim as the holes are.");
            if (!s.drawingOutline) {
                if (ImGui::Button("Draw an outline")) {
                    s.drawingOutline = true;
                    s.outline.clear();
                }
            } else {
                ImGui::Text("Click on the skull: %zu points", s.outline.size());
                ImGui::BeginDisabled(s.outline.size() < 3);
                if (ImGui::Button("Close the outline") && app.execute(document::addCylinderOutline(s.outline))) {
                    s.drawingOutline = false;
                    s.outline.clear();
                }
                ImGui::EndDisabled();
                ImGui::SameLine();
                if (ImGui::Button("Undo point") && !s.outline.empty()) s.outline.pop_back();
                ImGui::SameLine();
                if (ImGui::Button("Cancel")) {
                    s.drawingOutline = false;
                    s.outline.clear();
                }
            }
            for (std::size_t k = 0; k < p.plan.cylinderOutlines.size(); ++k) {
                ImGui::PushID(static_cast<int>(k));
                ImGui::Text("Outline %zu: %zu points", k + 1, p.plan.cylinderOutlines[k].size());
                ImGui::SameLine();
                if (ImGui::SmallButton("Remove")) app.execute(document::removeCylinderOutline(k));
                ImGui::PopID();
            }
            drawOutlines(app);
        }
        doneButton(app, 3, faceShown(app) ? "" : "Wait for the face");
        return;
    }
    section("Plan: levels in order, share of the displacement (DF)");
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
        fitting::FitStep& step = plan.steps[k];
        ImGui::PushID(static_cast<int>(k));
        ImGui::SetNextItemWidth(90);
        changed |= ImGui::InputInt("level", &step.level) && step.level >= 0 && step.level < levels;
        ImGui::SameLine();
        float df = static_cast<float>(step.displacementFraction);
        ImGui::SetNextItemWidth(120);
        ImGui::SliderFloat("DF", &df, 0.05f, 1.0f, "%.2f");
        step.displacementFraction = df;
        changed |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SameLine();
        if (ImGui::SmallButton("x") && plan.steps.size() > 1) {
            plan.steps.erase(plan.steps.begin() + static_cast<std::ptrdiff_t>(k));
            changed = true;
            ImGui::PopID();
            break;
        }
        ImGui::PopID();
    }
    if (ImGui::SmallButton("Add a step at the finest level")) {
        plan.steps.push_back({levels - 1, 1.0});
        changed = true;
    }
    section("Data sets at levels (none ticked: every level)");
    std::set<std::string> sets = {"extra"};
    for (const forensic::Dowel& d : p.dowels) sets.insert(d.set);
    for (const auto& [name, bound] : plan.dataSetLevels) sets.insert(name);
    for (const std::string& name : sets) {
        ImGui::Text("%-10s", name.c_str());
        for (int level = 0; level < levels; ++level) {
            ImGui::SameLine();
            std::vector<int>& bound = plan.dataSetLevels[name];
            bool on = std::find(bound.begin(), bound.end(), level) != bound.end();
            const std::string label = std::to_string(level) + "##" + name;
            if (ImGui::Checkbox(label.c_str(), &on)) {
                if (on)
                    bound.push_back(level);
                else
                    std::erase(bound, level);
                std::sort(bound.begin(), bound.end());
                changed = true;
            }
        }
    }
    std::erase_if(plan.dataSetLevels, [](const auto& entry) { return entry.second.empty(); });
    changed |= ImGui::Checkbox("Fit the tangent planes (face perpendicular to the dowels)", &plan.tangents);
    changed |= ImGui::Checkbox("Extra dowels between the standard ones", &plan.extraDowels);
    if (changed) app.execute(document::setPlan(plan));

    section("Residuals per dowel (mm at the tip, degrees of the normal)");
    if (!faceShown(app)) {
        ImGui::TextDisabled("Fitting...");
    } else {
        const document::Face& face = document.activeFace();
        const render::ResidualRamp ramp;
        // The project's dowels first; after them the automatic extra and vault guides, which the fit
        // follows only as far as the levels they are bound to allow (soft), so their residuals are apart.
        const std::vector<fitting::ConstraintResidual>& all = face.fitted.fit.residuals;
        const std::size_t own = std::min(p.dowels.size(), all.size());
        auto stats = [&](std::size_t begin, std::size_t end) {
            double maxD = 0.0, sum = 0.0;
            for (std::size_t i = begin; i < end; ++i) {
                maxD = std::max(maxD, all[i].distance);
                sum += all[i].distance;
            }
            return std::pair{maxD, end > begin ? sum / static_cast<double>(end - begin) : 0.0};
        };
        const auto [dowelMax, dowelMean] = stats(0, own);
        ImGui::Text("dowels: max %.3f mm, mean %.3f mm; %d iterations%s", dowelMax, dowelMean,
                    face.fitted.fit.iterations, face.fitted.fit.converged ? "" : " (not converged)");
        if (all.size() > own) {
            const methods::Reconstructor& recon = document.reconstructor();
            const std::size_t extras = recon.extraDowels().size(), vault = recon.vaultDowels().size();
            const auto [guideMax, guideMean] = stats(own, all.size());
            const std::string what = (extras ? std::to_string(extras) + " extra" : std::string()) +
                                     (extras && vault ? " and " : "") +
                                     (vault ? std::to_string(vault) + " vault" : std::string());
            ImGui::TextDisabled("%s guides (soft): max %.2f mm, mean %.2f mm", what.c_str(), guideMax, guideMean);
        }
        if (ImGui::BeginTable("residuals", 3,
                              ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV,
                              ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 12))) {
            ImGui::TableSetupColumn("dowel");
            ImGui::TableSetupColumn("tip mm");
            ImGui::TableSetupColumn("normal deg");
            ImGui::TableHeadersRow();
            for (std::size_t i = 0; i < p.dowels.size() && i < face.fitted.fit.residuals.size(); ++i) {
                const fitting::ConstraintResidual& r = face.fitted.fit.residuals[i];
                const Eigen::Vector3f c = ramp.colourAt(r.distance);
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(p.dowels[i].name.empty() ? "extra" : p.dowels[i].name.c_str());
                ImGui::TableNextColumn();
                ImGui::TextColored(ImVec4(c.x(), c.y(), c.z(), 1), "%.3f", r.distance);
                ImGui::TableNextColumn();
                if (r.normalAngleDeg >= 0) ImGui::Text("%.2f", r.normalAngleDeg);
            }
            ImGui::EndTable();
        }
    }
    doneButton(app, 3, faceShown(app) ? "" : "Wait for the fit");
}

}  // namespace likeness::studio

namespace likeness::studio {

void StepPanels::fitMouse(StudioApp& app, const Vec2& pixel) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    if (!s.drawingOutline || document.project().plan.method != methods::Method::Cylinder || !document.project().skull) return;
    if (!ImGui::IsMouseClicked(ImGuiMouseButton_Left)) return;
    const raycast::Hit hit = document.skull().scene().intersect(pickRay(app.camera(), pixel));
    if (hit.hit) s.outline.push_back(hit.point);
}

void StepPanels::drawOutlines(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const float scale = ImGui::GetIO().DisplayFramebufferScale.x > 0 ? ImGui::GetIO().DisplayFramebufferScale.x : 1.0f;
    auto polyline = [&](const std::vector<Vec3>& points, bool closed, ImU32 colour) {
        std::vector<ImVec2> screen;
        for (const Vec3& q : points) {
            const Vec2 px = app.camera().project(q);
            screen.emplace_back(static_cast<float>(px.x()) / scale, static_cast<float>(px.y()) / scale);
        }
        if (screen.size() >= 2)
            draw->AddPolyline(screen.data(), static_cast<int>(screen.size()), colour,
                              closed ? ImDrawFlags_Closed : ImDrawFlags_None, 2.0f);
        for (const ImVec2& q : screen) draw->AddCircleFilled(q, 3.0f, colour);
    };
    for (const auto& outline : app.document().project().plan.cylinderOutlines)
        polyline(outline, true, IM_COL32(255, 160, 40, 255));
    if (s.drawingOutline) polyline(s.outline, false, IM_COL32(80, 220, 255, 255));
}

}  // namespace likeness::studio

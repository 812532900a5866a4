// Step 2, Dowels: the catalogue with each landmark's description (unplaced ones marked); a click on the
// skull places the selected landmark, a drag moves the selected dowel along the surface; its direction by
// two angles or back to the skull normal; its depth typed or from the table; extra dowels; data sets.
// Picking goes through the camera's ray and the skull's raycast scene, never through GL read-back.
#include <cmath>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "studio/pick_ray.h"
#include "raycast/ray_scene.h"
#include "document/dowel_commands.h"
#include "studio/step_panels.h"

namespace likeness::studio {
namespace {

std::optional<std::size_t> dowelNamed(const project::Project& p, const std::string& name) {
    for (std::size_t i = 0; i < p.dowels.size(); ++i)
        if (p.dowels[i].name == name) return i;
    return std::nullopt;
}

}  // namespace

std::string StepPanels::skullKey(const project::Project& p) {
    if (!p.skull) return {};
    std::string key = p.skull->mesh.path + " " + std::to_string(p.skull->mesh.scale);
    if (p.orientation)
        for (const Vec3* v : {&p.orientation->front, &p.orientation->up})
            for (int k = 0; k < 3; ++k) key += " " + std::to_string((*v)[k]);
    return key;
}

void StepPanels::drawDowels(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    const project::Project& p = document.project();
    const forensic::LandmarkCatalogue& catalogue = document.catalogue();
    int unplaced = 0;
    for (const forensic::Landmark& l : catalogue.landmarks()) unplaced += dowelNamed(p, l.name) ? 0 : 1;
    ImGui::TextWrapped("%s: %zu landmarks, %d unplaced. Select one, then click on the skull; drag a dowel to move it.",
                       catalogue.title().c_str(), catalogue.landmarks().size(), unplaced);
    if (ImGui::BeginChild("catalogue", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 12), true)) {
        for (const forensic::Landmark& l : catalogue.landmarks()) {
            const std::optional<std::size_t> index = dowelNamed(p, l.name);
            const std::string label = std::to_string(l.number) + " " + l.name + (index ? "" : "   (unplaced)");
            if (!index) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.7f, 0.3f, 1));
            if (ImGui::Selectable(label.c_str(), s.landmark == l.name)) {
                s.landmark = l.name;
                s.dowel = index;
                s.addExtra = false;
            }
            if (!index) ImGui::PopStyleColor();
            if (ImGui::IsItemHovered() && !l.description.empty()) ImGui::SetTooltip("%s", l.description.c_str());
        }
        for (std::size_t i = 0; i < p.dowels.size(); ++i)
            if (p.dowels[i].name.empty()) {
                const std::string label = "extra dowel " + std::to_string(i) + "##extra" + std::to_string(i);
                if (ImGui::Selectable(label.c_str(), s.dowel == i)) {
                    s.dowel = i;
                    s.landmark.clear();
                }
            }
    }
    ImGui::EndChild();
    app.viewOptions().selectedDowel = s.dowel;
    if (const forensic::Landmark* l = s.landmark.empty() ? nullptr : catalogue.find(s.landmark))
        ImGui::TextWrapped("%s", l->description.c_str());

    if (s.dowel && *s.dowel < p.dowels.size()) {
        const std::size_t i = *s.dowel;
        StepPanels::section("Selected dowel");
        const std::array<double, 2> angles = document::dowelAngles(document, i);
        if (!ImGui::IsAnyItemActive()) {
            s.tilt = static_cast<float>(angles[0]);
            s.azimuth = static_cast<float>(angles[1]);
        }
        bool turned = ImGui::SliderFloat("Tilt", &s.tilt, 0.0f, 80.0f, "%.1f deg");
        turned |= ImGui::SliderFloat("Azimuth", &s.azimuth, -180.0f, 180.0f, "%.1f deg");
        if (ImGui::IsItemActivated()) nextDrag(app);
        if (turned)
            app.execute(document::setDowelDirection(i, document::dowelDirectionFromAngles(document, i, s.tilt, s.azimuth), drag(app)));
        if (ImGui::Button("Reset to skull normal")) app.execute(document::resetDowelDirection(i));
        const std::vector<double> depths =
            p.variants.active.empty() ? std::vector<double>() : document.depths(p.variants.active);
        if (i < depths.size())
            ImGui::Text("Depth %.2f mm (%s)", depths[i], p.dowels[i].depthMm ? "typed" : "from the table");
        ImGui::InputFloat("Depth (mm)", &s.depth, 0.5f, 1.0f, "%.2f");
        ImGui::SameLine();
        if (ImGui::Button("Set")) app.execute(document::setDowelDepth(i, static_cast<double>(s.depth)));
        if (!p.dowels[i].name.empty() && ImGui::Button("Depth from the table"))
            app.execute(document::setDowelDepth(i, std::nullopt));
        ImGui::InputText("Data set", &s.dataSet);
        ImGui::SameLine();
        if (ImGui::Button("Assign")) app.execute(document::assignDataSet({i}, s.dataSet));
        ImGui::Text("In data set \"%s\"", p.dowels[i].set.c_str());
        if (ImGui::Button("Remove dowel")) {
            if (app.execute(document::removeDowel(i))) s.dowel.reset();
        }
    }
    if (catalogue.name() == "rhine") {
        StepPanels::section("Automatic placement");
        ImGui::TextWrapped("Orients the skull (symmetry plane, Frankfurt horizontal from the orbits and ear "
                           "openings), finds the landmarks in its front, side and base projections and "
                           "places them; every dowel stays editable.");
        ImGui::InputFloat("Tilt (deg)", &s.frankfurtTilt, 1.0f, 5.0f, "%.1f");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Correct the estimated orientation: degrees about the left-right axis, positive "
                              "turns the face up. Place again to apply.");
        if (ImGui::Button("Place automatically") && p.skull && !app.job_.running()) {
            auto result = std::make_shared<StudioApp::PanelState::AutoPlacement>();
            result->tilt = s.frankfurtTilt;
            result->skullKey = skullKey(p);
            s.autoPlacement = result;
            const document::Document* doc = &document;
            const double tilt = s.frankfurtTilt;
            app.job_.start("Placing the landmarks automatically", [doc, result, tilt](const BackgroundJob::Progress& progress) {
                progress(0.1, "orienting the skull and locating the landmarks");
                result->dowels = document::automaticDowels(*doc, tilt, &result->report);
                result->ready = true;
            });
            if (!app.interactive_) app.finishBackgroundWork();
        }
        // (the job's thread writes the result; it is read once the job has ended)
        if (s.autoPlacement && !app.job_.running() && s.autoPlacement->ready && !s.autoPlacement->applied) {
            s.autoPlacement->applied = true;
            app.execute(document::placeAutomatically(s.autoPlacement->dowels));
        }
        // Shown for the skull it was made on only.
        if (s.autoPlacement && s.autoPlacement->skullKey != skullKey(p)) s.autoPlacement.reset();
        if (s.autoPlacement && s.autoPlacement->applied) {
            const StudioApp::PanelState::AutoPlacement& placement = *s.autoPlacement;
            const forensic::FrankfurtEstimate& fh = placement.report.frankfurt;
            if (fh.applied)
                ImGui::TextWrapped("Frankfurt horizontal found: the skull was turned %.1f deg (tilt %.1f).",
                                   fh.inputPitchDeg - placement.tilt, placement.tilt);
            else if (fh.found)
                ImGui::TextWrapped("Frankfurt horizontal found (%.1f deg), but in that frame %s: the skull's own "
                                   "orientation was kept; check the side view and correct with the tilt.",
                                   fh.inputPitchDeg, fh.failure.c_str());
            else
                ImGui::TextWrapped("No Frankfurt horizontal (%s): the skull's own orientation was kept (tilt %.1f); "
                                   "check the side view and correct with the tilt.",
                                   fh.failure.empty() ? "no ear opening found" : fh.failure.c_str(), placement.tilt);
            // An incomplete skull (no mandible, nasal bones or arch): what was left out and why; those
            // dowels can still be placed by hand.
            if (!placement.report.skipped.empty()) {
                ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Not placed (%zu):", placement.report.skipped.size());
                for (const forensic::SkippedLandmark& k : placement.report.skipped)
                    ImGui::BulletText("%s: %s", k.name.c_str(), k.reason.c_str());
            }
            const char* names[4] = {"porion left", "porion right", "orbitale left", "orbitale right"};
            const std::optional<Vec3>* points[4] = {&fh.porion[0], &fh.porion[1], &fh.orbitale[0], &fh.orbitale[1]};
            for (int k = 0; k < 4; ++k)
                if (*points[k])
                    ImGui::Text("%s  %.1f %.1f %.1f", names[k], (*points[k])->x(), (*points[k])->y(), (*points[k])->z());
                else
                    ImGui::TextDisabled("%s  not found", names[k]);
            // In the view: each side's Frankfurt line, porion to orbitale, and the points.
            ImDrawList* draw = ImGui::GetForegroundDrawList();
            const float scale = ImGui::GetIO().DisplayFramebufferScale.x > 0 ? ImGui::GetIO().DisplayFramebufferScale.x : 1.0f;
            auto screen = [&](const Vec3& q) {
                const Vec2 px = app.camera().project(q);
                return ImVec2(static_cast<float>(px.x()) / scale, static_cast<float>(px.y()) / scale);
            };
            const ImU32 colour = IM_COL32(255, 90, 200, 255);
            for (int side = 0; side < 2; ++side) {
                if (fh.porion[side] && fh.orbitale[side])
                    draw->AddLine(screen(*fh.porion[side]), screen(*fh.orbitale[side]), colour, 1.5f);
                for (const auto* q : {&fh.porion[side], &fh.orbitale[side]})
                    if (*q) draw->AddCircle(screen(**q), 5.0f, colour, 0, 2.0f);
            }
        }
    }
    StepPanels::section("Extra dowels");
    ImGui::Checkbox("Click adds an extra dowel", &s.addExtra);
    ImGui::InputFloat("Extra depth (mm)", &s.extraDepth, 0.5f, 1.0f, "%.2f");
    doneButton(app, 2, unplaced ? std::to_string(unplaced) + " landmarks are not placed yet" : "");
}

void StepPanels::dowelsMouse(StudioApp& app, const Vec2& pixel) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    const project::Project& p = document.project();
    if (!p.skull) return;
    const raycast::Hit hit = document.skull().scene().intersect(pickRay(app.camera(), pixel));
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        // A dowel base under the cursor (within 10 px) is picked for dragging; else the click places.
        std::optional<std::size_t> near;
        double best = 10.0 * ImGui::GetIO().DisplayFramebufferScale.x;
        for (std::size_t i = 0; i < p.dowels.size(); ++i) {
            const double d = (app.camera().project(p.dowels[i].position) - pixel).norm();
            if (d < best) best = d, near = i;
        }
        nextDrag(app);
        if (near) {
            s.dowel = near;
            s.landmark = p.dowels[*near].name;
        } else if (hit.hit && s.addExtra) {
            if (app.execute(document::addExtraDowel(hit.point, s.extraDepth))) s.dowel = document.project().dowels.size() - 1;
        } else if (hit.hit && !s.landmark.empty()) {
            if (app.execute(document::placeDowel(s.landmark, hit.point))) s.dowel = dowelNamed(document.project(), s.landmark);
        }
        return;
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && s.dowel && hit.hit && *s.dowel < p.dowels.size())
        app.execute(document::moveDowel(*s.dowel, hit.point, drag(app)));
}

}  // namespace likeness::studio

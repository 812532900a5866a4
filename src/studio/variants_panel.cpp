// Step 5, Variants: one face per depth table (builds, populations, sexes, ages), switched instantly (the
// cached reconstruction refits only the depths), or two side by side; sculpted detail is kept across them.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "document/case_commands.h"
#include "studio/step_panels.h"

namespace likeness::studio {

void StepPanels::drawVariants(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    const project::Project& p = document.project();
    section("Variants (click to show)");
    for (const project::VariantChoice& v : p.variants.variants) {
        const std::string label = v.name + "  (" + v.table + ")";
        if (ImGui::RadioButton(label.c_str(), v.name == p.variants.active) && v.name != p.variants.active)
            app.execute(document::setActiveVariant(v.name));
    }
    if (ImGui::Checkbox("Side by side with", &s.sideBySide)) app.invalidateView();
    ImGui::SameLine();
    if (ImGui::BeginCombo("##other", s.other.c_str())) {
        for (const project::VariantChoice& v : p.variants.variants)
            if (ImGui::Selectable(v.name.c_str(), v.name == s.other)) {
                s.other = v.name;
                app.invalidateView();
            }
        ImGui::EndCombo();
    }
    section("Add a variant from a depth table");
    ImGui::InputTextWithHint("Name", "obese", &s.newName);
    if (ImGui::BeginCombo("Table", s.newTable.c_str())) {
        for (const std::string& id : document.depthLibrary().ids())
            if (ImGui::Selectable(id.c_str(), id == s.newTable)) s.newTable = id;
        ImGui::EndCombo();
    }
    if (ImGui::Button("Add variant")) {
        project::VariantSet next = p.variants;
        next.variants.push_back({s.newName, s.newTable});
        if (next.active.empty()) next.active = s.newName;
        app.execute(document::setVariants(next));
    }
    ImGui::SameLine();
    if (ImGui::Button("Remove the shown one") && p.variants.variants.size() > 1) {
        project::VariantSet next = p.variants;
        std::erase_if(next.variants, [&](const project::VariantChoice& v) { return v.name == p.variants.active; });
        next.active = next.variants.front().name;
        app.execute(document::setVariants(next));
    }
    section("Your own depth tables (CSV in the columns of assets/tissue-depth)");
    for (const std::string& file : p.variants.tableFiles) {
        ImGui::PushID(file.c_str());
        if (ImGui::SmallButton("x")) app.execute(document::removeDepthTableFile(file));
        ImGui::PopID();
        ImGui::SameLine();
        ImGui::TextUnformatted(file.c_str());
    }
    ImGui::InputTextWithHint("CSV", "my-population.csv", &s.tableFile);
    ImGui::SameLine();
    if (ImGui::Button("Add tables") && !s.tableFile.empty() && app.execute(document::addDepthTableFile(s.tableFile)))
        s.tableFile.clear();
    doneButton(app, 5, p.variants.variants.empty() ? "Choose at least one depth table" : "");
}

}  // namespace likeness::studio

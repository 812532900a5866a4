// Step 7, Export: the faces as glTF/OBJ/PLY/STL, the JSON report, a turntable of PNGs and a sheet PNG of
// the front and profile of every variant.
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/error.h"
#include "studio/case_commands.h"
#include "studio/step_panels.h"
#include "studio/studio_export.h"

namespace likeness::studio {
namespace {

namespace fs = std::filesystem;

std::string besideProject(const Document& document, const std::string& name) {
    const fs::path folder = document.path().empty() ? fs::current_path() : fs::path(document.path()).parent_path();
    return (folder / name).string();
}

}  // namespace

void StepPanels::drawExport(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    Document& document = app.document();
    const ExportSettings& e = document.project().exports;
    if (s.exportPath.empty()) s.exportPath = e.mesh.empty() ? besideProject(document, "reconstruction.glb") : e.mesh;
    if (s.reportPath.empty()) s.reportPath = besideProject(document, "report.json");
    if (s.turntableFolder.empty()) s.turntableFolder = besideProject(document, "turntable");
    if (s.sheetPath.empty()) s.sheetPath = besideProject(document, "sheet.png");
    const auto attempt = [&](const char* what, const std::function<std::string()>& action) {
        try {
            message(app, action(), false);
        } catch (const Error& err) {
            message(app, std::string(what) + ": " + err.what(), true);
        }
    };
    section("Mesh (.glb/.gltf: skull and every variant; .obj/.ply/.stl: the shown face)");
    ImGui::InputText("File##export", &s.exportPath);
    if (ImGui::Button("Export mesh")) {
        ExportSettings next = e;
        next.mesh = s.exportPath;
        if (next != e) app.execute(setExportSettings(next));
        attempt("export", [&] {
            exportMesh(document, s.exportPath);
            return "Wrote " + s.exportPath;
        });
    }
    section("Report");
    ImGui::InputText("File##report", &s.reportPath);
    if (ImGui::Button("Write report"))
        attempt("report", [&] {
            writeJsonFile(s.reportPath, studioReport(document));
            return "Wrote " + s.reportPath;
        });
    section("Images");
    int angles = e.turntableAngles;
    ImGui::InputInt("Turntable angles", &angles);
    if (ImGui::IsItemDeactivatedAfterEdit() && angles != e.turntableAngles) {
        ExportSettings next = e;
        next.turntableAngles = angles;
        app.execute(setExportSettings(next));
    }
    ImGui::InputText("Folder", &s.turntableFolder);
    if (ImGui::Button("Write turntable"))
        attempt("turntable", [&] {
            const auto paths = writeTurntable(app, s.turntableFolder, e.turntableAngles, e.imageWidth, e.imageHeight);
            return "Wrote " + std::to_string(paths.size()) + " images in " + s.turntableFolder;
        });
    ImGui::InputText("Sheet", &s.sheetPath);
    if (ImGui::Button("Write sheet"))
        attempt("sheet", [&] {
            writePng(s.sheetPath, variantSheet(app, e.imageWidth / 2, e.imageHeight / 2));
            return "Wrote " + s.sheetPath;
        });
    doneButton(app, 7, "");
}

}  // namespace likeness::studio

// Step 7, Export: the faces as glTF/OBJ/PLY/STL, the JSON report, a turntable of PNGs and a sheet PNG of
// the front and profile of every variant.
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/error.h"
#include "core/json_file.h"
#include "core/png_file.h"
#include "document/case_commands.h"
#include "studio/step_panels.h"
#include "studio/studio_export.h"

namespace likeness::studio {
namespace {

namespace fs = std::filesystem;

std::string besideProject(const document::Document& document, const std::string& name) {
    const fs::path folder = document.path().empty() ? fs::current_path() : fs::path(document.path()).parent_path();
    return (folder / name).string();
}

}  // namespace

void StepPanels::drawExport(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    const project::ExportSettings& e = document.project().exports;
    if (s.exportPath.empty()) s.exportPath = e.mesh.empty() ? besideProject(document, "reconstruction.glb") : e.mesh;
    if (s.reportPath.empty()) s.reportPath = besideProject(document, "report.json");
    if (s.turntableFolder.empty()) s.turntableFolder = besideProject(document, "turntable");
    if (s.sheetPath.empty()) s.sheetPath = besideProject(document, "sheet.png");
    // Runs `action`; its message (if any) or its error goes to the status line.
    const auto attempt = [&](const char* what, const std::function<std::string()>& action) {
        try {
            const std::string said = action();
            if (!said.empty()) message(app, said, false);
            return true;
        } catch (const Error& err) {
            message(app, std::string(what) + ": " + err.what(), true);
            return false;
        }
    };
    const bool busy = app.job_.running() || s.turntable || s.sheet;
    // Meshes and the report are written off the UI thread (the faces not fitted yet are fitted there).
    const auto inBackground = [&](const std::string& title, std::function<void()> write, const std::string& done) {
        app.job_.start(title, [write](const BackgroundJob::Progress& progress) {
            progress(0.2, "fitting and writing");
            write();
        }, done);
        if (!app.interactive_) app.finishBackgroundWork();
    };
    ImGui::BeginDisabled(busy);
    section("Mesh (.glb/.gltf: skull and every variant; .obj/.ply/.stl: the shown face)");
    ImGui::InputText("File##export", &s.exportPath);
    if (ImGui::Button("Export mesh")) {
        project::ExportSettings next = e;
        next.mesh = s.exportPath;
        if (next == e || app.execute(document::setExportSettings(next))) {
            const std::string path = document.project().exports.mesh.empty() ? s.exportPath : document.project().exports.mesh;
            inBackground("Exporting " + path, [&document, path] { exportMesh(document, path); }, "Wrote " + path);
        }
    }
    section("Report");
    ImGui::InputText("File##report", &s.reportPath);
    if (ImGui::Button("Write report")) {
        const std::string path = s.reportPath;
        inBackground("Writing " + path, [&document, path] { writeJsonFile(path, studioReport(document)); },
                     "Wrote " + path);
    }
    section("Images");
    int angles = e.turntableAngles;
    ImGui::InputInt("Turntable angles", &angles);
    if (ImGui::IsItemDeactivatedAfterEdit() && angles != e.turntableAngles) {
        project::ExportSettings next = e;
        next.turntableAngles = angles;
        app.execute(document::setExportSettings(next));
    }
    ImGui::InputText("Folder", &s.turntableFolder);
    if (ImGui::Button("Write turntable"))
        attempt("turntable", [&] {
            s.turntable = std::make_shared<TurntableWriter>(app, s.turntableFolder, e.turntableAngles, e.imageWidth,
                                                             e.imageHeight);
            return "Writing " + std::to_string(e.turntableAngles) + " images in " + s.turntableFolder;
        });
    ImGui::InputText("Sheet", &s.sheetPath);
    if (ImGui::Button("Write sheet"))
        attempt("sheet", [&] {
            s.sheet = std::make_shared<SheetWriter>(app, e.imageWidth / 2, e.imageHeight / 2);
            return "Drawing the sheet";
        });
    ImGui::EndDisabled();
    // Images are drawn on the UI thread (they need its GL context), one per frame, with the progress shown.
    if (s.turntable) {
        ImGui::ProgressBar(static_cast<float>(s.turntable->written()) / s.turntable->total(), ImVec2(-1, 0),
                           ("turntable " + std::to_string(s.turntable->written()) + " / " +
                            std::to_string(s.turntable->total())).c_str());
        const bool cancel = ImGui::Button("Stop##turntable");
        const bool ok = attempt("turntable", [&] {
            if (!cancel) s.turntable->writeNext(app);
            return cancel || s.turntable->done() ? "Wrote " + std::to_string(s.turntable->written()) + " images in " +
                                                       s.turntableFolder
                                                 : std::string();
        });
        if (cancel || !ok || s.turntable->done()) s.turntable.reset();
    }
    if (s.sheet) {
        ImGui::ProgressBar(static_cast<float>(s.sheet->written()) / s.sheet->total(), ImVec2(-1, 0), "sheet");
        const bool ok = attempt("sheet", [&] {
            s.sheet->drawNext(app);
            if (!s.sheet->done()) return std::string();
            writePng(s.sheetPath, s.sheet->sheet());
            return "Wrote " + s.sheetPath;
        });
        if (!ok || s.sheet->done()) s.sheet.reset();
    }
    doneButton(app, 7, "");
}

}  // namespace likeness::studio

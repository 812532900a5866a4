// `likeness template build`: fits the template head to a head mesh and stores the default (u,v) of
// every catalogue landmark from the skin landmarks placed on that mesh.
#include <cstdio>
#include <limits>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "core/output_set.h"
#include "core/stopwatch.h"
#include "mesh/mesh_reader.h"
#include "mesh/mesh_writer.h"
#include "methods/template_head.h"
#include "methods/template_modes.h"
#include "spline/tessellate.h"

namespace likeness::cli {
namespace {

struct TemplateBuildArgs {
    std::string mesh;
    std::string landmarks;
    std::string out;
    double scale = 0.0;  // 0: the landmark file's transform scale
    std::string surfaceMesh;
    int faceLevels = methods::HeadMeshFitOptions{}.faceLevels;
    int reparameterisations = methods::HeadMeshFitOptions{}.reparameterisations;
    std::string modes;
    int modeCount = -1;
    double cropBelow = std::numeric_limits<double>::quiet_NaN();
    double cropTilt = 0.0;
};

// Projects the model's identity modes onto the template and reports how well they reproduce it.
void addModes(const TemplateBuildArgs& a, const forensic::SkinLandmarks& landmarks, methods::TemplateBuild& build) {
    Stopwatch clock;
    const auto local = methods::modesInTemplateFrame(
        landmarks.transform, methods::readVertexModes(a.modes, static_cast<int>(build.mesh.vertexCount()), a.modeCount));
    methods::TemplateHead& t = build.head;
    t.modes = std::make_shared<methods::HeadModes>(methods::templateModes(build, local));
    t.modesSource = std::filesystem::path(a.modes).filename().string() + ", modes 1-" + std::to_string(local.size());
    const methods::ModeFidelity f = methods::modeFidelity(t.surface, *t.modes, build.mesh, local, t.face);
    double worst = 0.0;
    int worstMode = 0;
    for (std::size_t k = 0; k < f.rmsErrorMm.size(); ++k)
        if (f.rmsErrorMm[k] > worst) worst = f.rmsErrorMm[(worstMode = static_cast<int>(k))];
    std::printf("modes: %zu projected in %.2f s; at %d face vertices, rms error mode 1 %.3f mm (of %.2f mm), "
                "largest %.3f mm (mode %d, of %.2f mm)\n",
                local.size(), clock.elapsedMs() / 1000.0, f.vertices, f.rmsErrorMm.front(), f.rmsModeMm.front(), worst,
                worstMode + 1, f.rmsModeMm[worstMode]);
}

int runTemplateBuild(const TemplateBuildArgs& a) {
    Stopwatch total;
    OutputSet outputs({a.mesh, a.landmarks, a.modes});
    const std::string stagedTemplate = outputs.stage(a.out);
    const std::string stagedSurface = a.surfaceMesh.empty() ? std::string() : outputs.stage(a.surfaceMesh);
    // The landmarks first: a small file whose errors should not wait for a large mesh.
    forensic::SkinLandmarks landmarks = forensic::readSkinLandmarks(a.landmarks);
    const mesh::TriangleMesh m = mesh::readMesh(a.mesh);
    if (a.scale > 0.0) {
        // Keep the frame's origin where the file puts it: scale the translation with the mesh.
        landmarks.transform.translation *= a.scale / landmarks.transform.scale;
        landmarks.transform.scale = a.scale;
    }
    methods::TemplateBuildOptions options;
    options.sourceMesh = std::filesystem::path(a.mesh).filename().string();
    options.fit.faceLevels = a.faceLevels;
    options.fit.reparameterisations = a.reparameterisations;
    options.cropBelowY = a.cropBelow;
    options.cropTiltDeg = a.cropTilt;
    methods::TemplateBuild build = methods::buildTemplate(m, landmarks, options);
    if (!a.modes.empty()) addModes(a, landmarks, build);
    methods::TemplateHead& t = build.head;
    if (t.modes) t.modesFile = std::filesystem::path(a.out).stem().string() + ".modes.f32";
    const std::string stagedModes =
        t.modes ? outputs.stage((std::filesystem::path(a.out).parent_path() / t.modesFile).string()) : std::string();
    methods::writeTemplate(stagedTemplate, t, stagedModes);

    std::printf("mesh: %s, %zu triangles; scale %.4g mm per unit\n", a.mesh.c_str(), m.faceCount(), t.transform.scale);
    std::printf("template: %d levels, %dx%d cells at level 0\n", t.surface.levelCount(), t.surface.domain(0).cellsU,
                t.surface.domain(0).cellsV);
    std::fputs(methods::formatHeadFitReport(build.report).c_str(), stdout);
    double worst = 0.0;
    std::string worstName;
    for (const methods::TemplateLandmark& l : t.landmarks)
        if (l.distance > worst) {
            worst = l.distance;
            worstName = l.name;
        }
    std::printf("landmarks: %zu, largest |S(uv) - skin| %.3f mm (%s)\n", t.landmarks.size(), worst, worstName.c_str());
    std::string covered;
    for (const std::string& c : methods::coveredCatalogues(t)) covered += (covered.empty() ? "" : ", ") + c;
    std::printf("catalogues covered: %s\n", covered.c_str());
    if (!a.surfaceMesh.empty()) {
        mesh::writeMesh(stagedSurface, spline::tessellate(t.surface, {256, 256, true}));
        std::printf("wrote %s\n", a.surfaceMesh.c_str());
    }
    outputs.commit();
    std::printf("wrote %s (total %.2f s)\n", a.out.c_str(), total.elapsedMs() / 1000.0);
    return 0;
}

}  // namespace

void addTemplateCommand(CLI::App& app, Runner& run) {
    CLI::App* group = app.add_subcommand("template", "Template heads");
    group->require_subcommand(1);
    auto a = std::make_shared<TemplateBuildArgs>();
    CLI::App* cmd = group->add_subcommand("build", "Fit the template head to a head mesh (likeness-template/1 JSON)");
    cmd->add_option("--mesh", a->mesh, "Head mesh (.obj .stl .ply .off .gltf .glb)")->required();
    cmd->add_option("--landmarks", a->landmarks,
                    "Skin landmarks on that mesh, with its transform (likeness-skin-landmarks/1)")
        ->required();
    cmd->add_option("--out", a->out, "Output template (.json)")->required();
    cmd->add_option("--scale", a->scale, "Mesh units -> mm, replacing the landmark file's scale")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--surface-mesh", a->surfaceMesh, "Also write the fitted surface, tessellated (.ply .obj ...)");
    cmd->add_option("--face-levels", a->faceLevels, "Levels refined over the face beyond level 1")
        ->capture_default_str()
        ->check(CLI::Range(0, 3));
    cmd->add_option("--reparameterisations", a->reparameterisations, "Closest-point re-parameterisations")
        ->capture_default_str()
        ->check(CLI::Range(0, 20));
    cmd->add_option("--crop-below", a->cropBelow,
                    "Leave out the mesh below this height, template frame mm (a mesh that runs down to the shoulders)");
    cmd->add_option("--crop-tilt", a->cropTilt, "Tilt of the --crop-below cut, degrees, rising towards the back")
        ->check(CLI::Range(-60.0, 60.0));
    cmd->add_option("--modes", a->modes,
                    "Identity modes of the mesh's model: float32 [mode][vertex][xyz] displacements, the mesh's units")
        ->check(CLI::ExistingFile);
    cmd->add_option("--mode-count", a->modeCount, "Modes to keep (the first; all by default)")
        ->check(CLI::PositiveNumber);
    cmd->callback([a, &run] { run = [a] { return runTemplateBuild(*a); }; });
}

}  // namespace likeness::cli

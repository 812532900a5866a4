// `likeness render`: a case drawn with OpenGL off screen (EGL: no display, no GPU needed) into a PNG — the
// skull, a face translucent over it and the dowels coloured by their fit residual, from a standard view.
// With no input it renders the sample case's reconstruction (build/sample/reconstruction.glb, written by
// `likeness reconstruct`). --bench-frames N times the frames instead of only writing the image.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/commands.h"
#include "cli/frame_option.h"
#include "cli/sample_directory.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/stopwatch.h"
#include "forensic/anatomical_frame.h"
#include "forensic/assets_directory.h"
#include "forensic/depth_lookup.h"
#include "forensic/dowel_file.h"
#include "forensic/dowel_placement.h"
#include "forensic/landmark_catalogue.h"
#include "forensic/tissue_depth_library.h"
#include "mesh/gltf_reader.h"
#include "mesh/mesh_reader.h"
#include "render/capture_scene.h"
#include "render/offscreen_context.h"
#include "render/offscreen_target.h"

namespace likeness::cli {
namespace {

namespace fs = std::filesystem;
using MeshPtr = std::shared_ptr<const mesh::TriangleMesh>;

struct RenderArgs {
    std::string skull, dowels, face, reconstruction, variant;
    std::string table = "rhine:american-caucasian:male:normal";
    std::string view = "front";
    std::string size = "1280x800";
    std::string frame;  // empty: from the dowels' names, else the file's axes
    double opacity = 0.6;
    double rampMaxMm = 1.0;
    bool wireframe = false;
    bool orthographic = false;
    int samples = 4;
    int benchFrames = 0;
    std::string out;
};

// What the inputs hold, before it becomes a render::Scene.
struct CaseContent {
    MeshPtr skull, face, dowelMesh;
    std::string faceName = "face";
    std::vector<render::SceneDowel> dowels;
    forensic::DowelSet named;  // dowel names and bases, for the anatomical frame
};

std::array<int, 2> parseSize(const std::string& text) {
    int w = 0, h = 0;
    char x = 0, rest = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 1 || h < 1)
        throw Error("--size: expected WIDTHxHEIGHT in pixels, like 1280x800, got '" + text + "'");
    return {w, h};
}

MeshPtr readShared(const std::string& path, bool skull) {
    mesh::ReadOptions options;
    options.expectSkull = skull;
    return std::make_shared<const mesh::TriangleMesh>(mesh::readMesh(path, options));
}

// The scene `likeness reconstruct` writes (nodes skull, face-<variant>, dowels) and, when it lies next to
// it, its report (<stem>-report.json): the dowels with the chosen variant's depths and residuals.
void loadReconstruction(const std::string& path, const std::string& variant, CaseContent& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open (write it with `likeness reconstruct`, or pass --skull/--face)");
    std::vector<mesh::NamedMesh> nodes = mesh::readGltfScene(in, path, fs::path(path).parent_path().string());
    std::vector<std::string> variants;
    for (const mesh::NamedMesh& n : nodes)
        if (n.name.rfind("face-", 0) == 0) variants.push_back(n.name.substr(5));
    std::string chosen = variant;
    if (chosen.empty() && !variants.empty())
        chosen = std::find(variants.begin(), variants.end(), "normal") != variants.end() ? "normal" : variants[0];
    if (!chosen.empty() && std::find(variants.begin(), variants.end(), chosen) == variants.end()) {
        std::string list;
        for (const std::string& v : variants) list += (list.empty() ? "" : ", ") + v;
        throw Error(path + ": no face for variant '" + chosen +
                    "' (the scene has: " + (list.empty() ? "no face" : list) + ")");
    }
    for (mesh::NamedMesh& n : nodes) {
        if (n.name == "skull") out.skull = std::make_shared<const mesh::TriangleMesh>(std::move(n.mesh));
        if (n.name == "face-" + chosen) {
            out.face = std::make_shared<const mesh::TriangleMesh>(std::move(n.mesh));
            out.faceName = n.name;
        }
        if (n.name == "dowels") out.dowelMesh = std::make_shared<const mesh::TriangleMesh>(std::move(n.mesh));
    }
    const std::string reportPath = fs::path(path).replace_extension("").string() + "-report.json";
    if (chosen.empty() || !fs::exists(reportPath)) return;
    const Json report = readJsonFile(reportPath);
    for (const Json& e : requireField(report, "dowels", reportPath)) {
        const std::string name = e.value("name", std::string());
        const std::string where = reportPath + ": dowel '" + name + "'";
        const Json& fit = requireField(requireField(e, "variants", where), chosen, where + " variants");
        forensic::Dowel d;
        d.name = name;
        d.position = vec3FromJson(requireField(e, "position", where), where + " position");
        d.direction = vec3FromJson(requireField(e, "direction", where), where + " direction");
        render::SceneDowel s;
        s.base = d.position;
        s.tip = d.position + requireField(fit, "depth_mm", where).get<double>() * d.direction;
        s.residualMm = requireField(fit, "residual_mm", where).get<double>();
        out.dowels.push_back(s);
        out.named.dowels.push_back(d);
    }
    out.dowelMesh.reset();  // drawn from the report instead
}

// A dowel file: bases snapped to the skull, missing directions the skull normal, missing depths from
// `tableId`. Not fitted, so drawn without a residual colour.
void loadDowelFile(const std::string& path, const std::string& tableId, CaseContent& out) {
    forensic::DowelSet set = forensic::readDowelFile(path);
    const bool needSkull =
        std::any_of(set.dowels.begin(), set.dowels.end(), [](const forensic::Dowel& d) { return !d.hasDirection; });
    if (needSkull) {
        if (!out.skull) throw Error(path + ": dowels without a direction need a skull (--skull) for its normals");
        forensic::PlacementOptions placement;
        placement.context = path;
        forensic::placeDowels(forensic::SkullModel(*out.skull), set, placement);
    }
    std::vector<std::string> names;
    for (const forensic::Dowel& d : set.dowels)
        if (!d.depthMm) {
            if (d.name.empty()) throw Error(path + ": an unnamed dowel has no depth_mm");
            names.push_back(d.name);
        }
    if (!names.empty()) {
        const std::string assets = forensic::assetsDirectory();
        const auto library = forensic::TissueDepthLibrary::loadDirectory(assets + "/tissue-depth");
        const forensic::LandmarkCatalogue catalogue =
            forensic::loadLandmarkCatalogue(assets, set.landmarkSet.empty() ? "rhine" : set.landmarkSet);
        forensic::DepthLookupOptions options;
        options.catalogue = &catalogue;
        const forensic::DepthLookup lookup = forensic::lookupDepths(library, tableId, names, options);
        std::size_t next = 0;
        for (forensic::Dowel& d : set.dowels)
            if (!d.depthMm) d.depthMm = lookup.depths[next++].depthMm;
    }
    out.dowels.clear();
    for (const forensic::Dowel& d : set.dowels) {
        render::SceneDowel s;
        s.base = d.position;
        s.tip = d.tip();
        out.dowels.push_back(s);
    }
    out.named = set;
    out.dowelMesh.reset();
}

render::Scene sceneOf(const CaseContent& c, const RenderArgs& a) {
    render::Scene scene;
    if (c.skull) {
        render::SceneMesh skull;
        skull.name = "skull";
        skull.mesh = c.skull;
        skull.material = render::Material::Bone;
        skull.wireframe = a.wireframe && !c.face;
        scene.meshes.push_back(skull);
    }
    if (c.dowelMesh) {
        render::SceneMesh sticks;
        sticks.name = "dowels";
        sticks.mesh = c.dowelMesh;
        sticks.material = render::Material::Plain;
        sticks.colour = scene.dowelStyle.unfitted;
        scene.meshes.push_back(sticks);
    }
    if (c.face) {
        render::SceneMesh face;
        face.name = c.faceName;
        face.mesh = c.face;
        face.material = render::Material::Skin;
        face.opacity = static_cast<float>(a.opacity);
        face.wireframe = a.wireframe;
        scene.meshes.push_back(face);
    }
    scene.dowels = c.dowels;
    scene.dowelStyle.ramp.redMm = a.rampMaxMm;
    return scene;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Times `frames` frames of the scene into an off-screen target of the output size, each ended by glFinish:
// drawing alone, and drawing after re-uploading the face (what an interactive refit costs the renderer).
void benchmark(render::SceneRenderer& renderer, render::Scene scene, render::Camera camera, int width, int height,
               int samples, int frames) {
    render::OffscreenTarget target(width, height, samples);
    target.bind();
    camera.setViewport(width, height);
    std::size_t triangles = 0;
    for (const render::SceneMesh& m : scene.meshes) triangles += m.mesh->faceCount();
    render::SceneMesh* face = nullptr;
    for (render::SceneMesh& m : scene.meshes)
        if (m.material == render::Material::Skin) face = &m;
    std::printf("frame benchmark: %d x %d, %dx multisampling, %zu triangles, %zu dowels, %d frames each\n", width,
                height, target.samples(), triangles, scene.dowels.size(), frames);
    std::printf("| %-24s | %9s | %9s | %9s | %13s |\n", "frame", "median ms", "min ms", "max ms", "CPU ms/frame");
    std::printf("|%s|%s|%s|%s|%s|\n", std::string(26, '-').c_str(), std::string(11, '-').c_str(),
                std::string(11, '-').c_str(), std::string(11, '-').c_str(), std::string(15, '-').c_str());
    for (int pass = 0; pass < (face ? 2 : 1); ++pass) {
        std::vector<double> ms;
        std::clock_t cpu = 0;
        for (int k = -3; k < frames; ++k) {  // three frames of warm-up
            Stopwatch clock;
            const std::clock_t cpuStart = std::clock();
            if (pass == 1) ++face->revision;
            renderer.render(scene, camera);
            render::SceneRenderer::finish();
            if (k < 0) continue;
            ms.push_back(clock.elapsedMs());
            cpu += std::clock() - cpuStart;
        }
        // CPU time of every thread of the process (llvmpipe's included): wall time on a machine shared with
        // other work overstates what the frame costs.
        std::printf("| %-24s | %9.2f | %9.2f | %9.2f | %13.2f |\n", pass == 0 ? "draw" : "draw + face re-upload",
                    median(ms), *std::min_element(ms.begin(), ms.end()), *std::max_element(ms.begin(), ms.end()),
                    1000.0 * cpu / CLOCKS_PER_SEC / frames);
    }
}

int runRender(RenderArgs a) {
    const std::array<int, 2> size = parseSize(a.size);
    const render::StandardView view = render::standardViewNamed(a.view);
    if (a.skull.empty() && a.face.empty() && a.reconstruction.empty()) {
        a.reconstruction = sampleDirectory() + "/reconstruction.glb";
        if (!fs::exists(a.reconstruction))
            throw Error(a.reconstruction +
                        ": not found (run `likeness reconstruct` first, or pass --skull, --face "
                        "or --reconstruction)");
    }
    CaseContent content;
    if (!a.reconstruction.empty()) loadReconstruction(a.reconstruction, a.variant, content);
    if (!a.skull.empty()) content.skull = readShared(a.skull, true);
    if (!a.face.empty()) content.face = readShared(a.face, false);
    if (!a.dowels.empty()) loadDowelFile(a.dowels, a.table, content);
    const render::Scene scene = sceneOf(content, a);
    if (scene.meshes.empty() && scene.dowels.empty()) throw Error("nothing to render");

    // Orientation: --frame, else the dowels' names, else the file's own axes.
    AnatomicalFrame frame;
    std::string frameSource = "the file's axes (+Y up, +Z anterior)";
    if (!a.frame.empty()) {
        frame = AnatomicalFrame::fromRotation(parseFrameOption(a.frame));
        frameSource = "--frame " + a.frame;
    } else if (const std::optional<AnatomicalFrame> named = forensic::anatomicalFrameFromDowels(content.named)) {
        frame = AnatomicalFrame::fromRotation(named->rotation);
        frameSource = "the dowels' landmarks";
    }
    render::Camera camera;
    camera.setViewport(size[0], size[1]);
    camera.setOrthographic(a.orthographic);
    camera.lookFrom(view, frame);
    camera.fit(scene.bounds());

    const render::OffscreenContext context;
    render::SceneRenderer renderer;
    render::CaptureOptions capture;
    capture.width = size[0];
    capture.height = size[1];
    capture.samples = a.samples;
    const RgbImage image = render::captureScene(renderer, scene, camera, capture);
    writePng(a.out, image);
    std::printf(
        "render: %s, %d x %d, %s view, %zu meshes, %zu dowels; oriented by %s (up %.2f %.2f %.2f, anterior "
        "%.2f %.2f %.2f); %s\n",
        a.out.c_str(), image.width, image.height, std::string(render::standardViewName(view)).c_str(),
        scene.meshes.size(), scene.dowels.size(), frameSource.c_str(), frame.up().x(), frame.up().y(), frame.up().z(),
        frame.anterior().x(), frame.anterior().y(), frame.anterior().z(), context.description().c_str());
    if (a.benchFrames > 0) benchmark(renderer, scene, camera, size[0], size[1], a.samples, a.benchFrames);
    return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, Runner& run) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Render a case with OpenGL off screen to a PNG (default: the sample case's reconstruction)");
    cmd->add_option("--skull", a->skull, "Skull mesh, mm (OBJ, STL, PLY, OFF, glTF)");
    cmd->add_option("--dowels", a->dowels, "Dowel file, likeness-dowels/1 (needs a skull for missing directions)");
    cmd->add_option("--face", a->face, "Face mesh, mm, drawn translucent over the skull");
    cmd->add_option(
        "--reconstruction", a->reconstruction,
        "Scene from `likeness reconstruct` (nodes skull, face-<variant>, dowels; its report for residuals)");
    cmd->add_option("--variant", a->variant, "Face of the reconstruction to draw (default: normal, else the first)");
    cmd->add_option("--table", a->table, "Depth table for dowels of --dowels without depth_mm")->capture_default_str();
    cmd->add_option("--view", a->view, "front, back, left, right, top or three-quarter")->capture_default_str();
    cmd->add_option("--frame", a->frame,
                    "Skull axes that are the subject's left, up and anterior, e.g. \"x,z,-y\" (default: from the "
                    "dowels' landmarks, else x,y,z)");
    cmd->add_option("--size", a->size, "Image size WIDTHxHEIGHT in pixels")->capture_default_str();
    cmd->add_option("--opacity", a->opacity, "Opacity of the face over the skull")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--residual-max", a->rampMaxMm, "Residual (mm) drawn red; 0 mm is green, half of it yellow")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_flag("--wireframe", a->wireframe, "Draw the face's triangle edges (the skull's when there is no face)");
    cmd->add_flag("--orthographic", a->orthographic, "Parallel projection instead of perspective");
    cmd->add_option("--samples", a->samples, "Multisampling per pixel (1: none)")
        ->check(CLI::Range(1, 16))
        ->capture_default_str();
    cmd->add_option("--bench-frames", a->benchFrames, "Also time N frames and print the median frame time")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--out", a->out, "PNG file to write")->required();
    cmd->callback([&run, a] { run = [a] { return runRender(*a); }; });
}

}  // namespace likeness::cli

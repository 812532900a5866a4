// `likeness reconstruct`: a skull and its dowels in, one face per depth set out (seed 002, "Facial
// Reconstruction"; --method template-free: seed 000's network method; --method cylinder: seed 001's
// cylinder projection). With no arguments it reconstructs the sample case: the CGAL sample skull with
// Rhine's 32 dowels, the three Rhine American Caucasian male builds, one glTF scene and a report
// (likeness-reconstruction-report/2, reconstruction/reconstruction_report.h).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/sample_directory.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_set.h"
#include "core/stopwatch.h"
#include "forensic/assets_directory.h"
#include "forensic/dowel_mesh.h"
#include "mesh/gltf_writer.h"
#include "mesh/mesh_writer.h"
#include "reconstruction/face_uncertainty.h"
#include "reconstruction/load_case.h"
#include "reconstruction/make_method.h"
#include "reconstruction/missing_landmarks.h"
#include "reconstruction/reconstruction_report.h"
#include "reconstruction/template_library.h"

namespace likeness::cli {
namespace {

namespace fs = std::filesystem;

struct ReconstructArgs {
    reconstruction::CaseInputs in;
    std::string table = "rhine:american-caucasian:male:normal";
    std::vector<std::string> groups;
    std::vector<std::string> tables;
    std::string method = "hspline";
    std::string out;
    std::string report;
    bool extra = false, noExtra = false;
    bool noVault = false;
    bool anisotropic = false;
};

bool isScene(const std::string& out) {
    const std::string ext = fs::path(out).extension().string();
    return ext == ".glb" || ext == ".gltf";
}

// Where the faces go, by the extension of `out`: a glTF scene (skull, a face per variant, the first variant's
// dowels), one mesh, or one mesh per variant named <out>-<variant>.
std::vector<std::string> facePaths(const std::string& out, const std::vector<reconstruction::VariantChoice>& variants) {
    if (isScene(out) || variants.size() == 1) return {out};
    const fs::path p(out);
    std::vector<std::string> paths;
    for (const reconstruction::VariantChoice& v : variants)
        paths.push_back((p.parent_path() / (p.stem().string() + "-" + v.name + p.extension().string())).string());
    return paths;
}

// Writes the faces to `paths` (staged names of facePaths(out, ...), same extensions).
void writeFaces(const std::string& out, const std::vector<std::string>& paths, const reconstruction::Case& c,
                const std::vector<methods::MethodFace>& faces) {
    if (!isScene(out)) {
        for (std::size_t k = 0; k < faces.size(); ++k) mesh::writeMesh(paths[k], faces[k].mesh);
        return;
    }
    std::vector<mesh::NamedMesh> scene;
    scene.push_back({"skull", c.skull->mesh()});
    for (std::size_t k = 0; k < faces.size(); ++k) scene.push_back({"face-" + c.variants[k].name, faces[k].mesh});
    std::vector<Vec3> bases;
    for (const forensic::Dowel& d : c.dowels.dowels) bases.push_back(d.position);
    const std::vector<Vec3> tips(faces[0].tips.begin(), faces[0].tips.begin() + static_cast<std::ptrdiff_t>(bases.size()));
    scene.push_back({"dowels", forensic::dowelMesh(bases, tips)});
    mesh::writeGltfScene(paths[0], scene);
}

// The files the case reads (an output may not name one of them).
std::vector<std::string> inputFiles(const reconstruction::CaseInputs& in) {
    std::vector<std::string> files{in.skull, in.dowels, in.network};
    if (in.method == methods::Method::HSpline) files.push_back(reconstruction::resolveTemplate(in.templateHead, in.sampleDir));
    files.insert(files.end(), in.tableFiles.begin(), in.tableFiles.end());
    return files;
}

// The case's inputs from the options, the sample case filling what is not given.
reconstruction::CaseInputs caseInputs(ReconstructArgs a) {
    reconstruction::CaseInputs in = std::move(a.in);
    const std::string sample = sampleDirectory();
    if (in.skull.empty()) in.skull = sample + "/skull.ply";
    if (in.dowels.empty()) in.dowels = forensic::assetsDirectory() + "/cases/cgal-skull/dowels.json";
    if (in.templateHead.empty()) in.templateHead = reconstruction::kDefaultTemplate;
    in.sampleDir = sample;
    if (a.groups.empty() && a.tables.empty()) a.groups = {"emaciated", "normal", "obese"};
    in.variants = reconstruction::variantChoices(a.table, a.groups, a.tables);
    in.method = methods::parseMethod(a.method, "--method");
    in.hspline.extraDowels = a.extra && !a.noExtra;
    in.hspline.vaultDowels = !a.noVault;
    in.hspline.alignment.anisotropic = a.anisotropic;
    return in;
}

int runReconstruct(const ReconstructArgs& a) {
    Stopwatch total;
    const reconstruction::CaseInputs in = caseInputs(a);
    const std::string out = a.out.empty() ? sampleDirectory() + "/reconstruction.glb" : a.out;
    // The tables and the fill policy first: an unknown id fails before any heavy work.
    reconstruction::checkTables(in);
    std::vector<std::string> needed{in.skull};
    if (in.method == methods::Method::HSpline)
        needed.push_back(reconstruction::resolveTemplate(in.templateHead, in.sampleDir));
    for (const std::string& path : needed)
        if (!fs::exists(path))
            throw Error(path +
                        ": not found (the sample case is prepared by tools/setup.sh; or pass --skull/--template)");

    // Every output is named before any work; all are put in place together at the end.
    OutputSet outputs(inputFiles(in));
    const std::vector<std::string> written = facePaths(out, in.variants);
    std::vector<std::string> staged;
    for (const std::string& path : written) staged.push_back(outputs.stage(path));
    const std::string reportPath =
        a.report.empty() ? (fs::path(out).replace_extension("").string() + "-report.json") : a.report;
    const std::string stagedReport = outputs.stage(reportPath);

    const reconstruction::Case c = reconstruction::loadCase(in);
    const std::unique_ptr<methods::ReconstructionMethod> method = reconstruction::makeMethod(c);
    std::printf("%s\n", method->setupSummary().c_str());
    const std::string missing = reconstruction::missingLandmarksSummary(reconstruction::missingLandmarks(c.dowels),
                                                                        c.dowels, methods::methodName(c.method));
    if (!missing.empty()) std::printf("%s\n", missing.c_str());
    std::vector<methods::MethodFace> faces;
    for (const reconstruction::DepthVariant& v : c.variants) {
        faces.push_back(method->face(v.depths));
        const std::string fills = v.fills.empty() ? "" : ", " + std::to_string(v.fills.size()) + " depths filled";
        std::printf("  %-12s %-42s %s%s\n", v.name.c_str(), v.tableId.c_str(),
                    method->faceSummary(faces.back()).c_str(), fills.c_str());
    }
    reconstruction::attachUncertainty(faces);
    writeFaces(out, staged, c, faces);

    Json report = reconstruction::reconstructionReport(c, *method, faces);
    report["total_ms"] = total.elapsedMs();
    report["outputs"] = written;
    writeJsonFile(stagedReport, report);
    outputs.commit();
    for (const std::string& w : written) std::printf("wrote %s\n", w.c_str());
    std::printf("wrote %s (%.0f ms in all)\n", reportPath.c_str(), total.elapsedMs());
    return 0;
}

}  // namespace

void addReconstructCommand(CLI::App& app, Runner& run) {
    auto a = std::make_shared<ReconstructArgs>();
    CLI::App* cmd = app.add_subcommand(
        "reconstruct",
        "Reconstruct the face over a skull's dowels (template fit or cylinder projection), one face per depth set "
        "(default: the sample case)");
    cmd->add_option("--skull", a->in.skull, "Skull mesh, mm (default: the sample skull)");
    cmd->add_option("--dowels", a->in.dowels, "Dowel file, likeness-dowels/1 (default: the sample case's)");
    cmd->add_option("--table", a->table, "Depth table id; --variants replaces its last part")->capture_default_str();
    auto* variants =
        cmd->add_option("--variants", a->groups, "Builds or age groups of --table, e.g. emaciated,normal,obese")
            ->delimiter(',');
    cmd->add_option("--tables", a->tables, "Explicit table ids, one face each")->delimiter(',')->excludes(variants);
    cmd->add_option("--csv", a->in.tableFiles, "Extra depth table CSV (same columns); repeatable")
        ->check(CLI::ExistingFile);
    cmd->add_option("--template", a->in.templateHead,
                    "Template head: ict (the default), makehuman, cgal, or a likeness-template/1 file");
    cmd->add_option("--prior", a->in.prior,
                    "H-spline: modes (fit the template's identity modes to the tips first) or none (the template alone)")
        ->check(CLI::IsMember({"modes", "none"}))
        ->capture_default_str();
    cmd->add_option("--modes", a->in.modeCount, "H-spline: identity modes the prior uses (default: all the template has)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--method", a->method,
                    "hspline (fit the template head), template-free (seed 000's landmark network) or cylinder "
                    "(seed 001's projection)")
        ->check(CLI::IsMember({"hspline", "template-free", "cylinder"}))
        ->capture_default_str();
    cmd->add_option("--network", a->in.network, "template-free: reference network JSON (default: the catalogue's)");
    cmd->add_option("--lod", a->in.templateFree.levelOfDetail, "template-free: segments per network edge")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    cmd->add_option("--d-max", a->in.templateFree.maxProjectionMm, "template-free: projection distance limit, mm")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--d-max-out", a->in.templateFree.maxOutwardMm,
                    "template-free: limit for bone outside the network, mm (default: --d-max)");
    cmd->add_flag(
        "--no-fill", [a](std::int64_t) { a->in.templateFree.fillHoles = false; },
        "template-free: leave the points beyond --d-max out (holes) instead of filling them");
    cmd->add_option("--fill", a->in.fill, "Missing depths: none, nearest-build, nearest-age-group")
        ->capture_default_str();
    cmd->add_option("--out", a->out, "Output: .glb/.gltf scene, or .ply/.obj/.stl face(s)");
    cmd->add_option("--report", a->report, "Report JSON (default: <out>-report.json)");
    cmd->add_flag("--extra", a->extra,
                  "Extra dowels between the standard ones (seed 000's interpolated points; off by default: on "
                  "mean-skull-skin they make the face worse, on cthead 0.1-0.2 mm better; docs/accuracy.md)");
    cmd->add_flag("--no-extra", a->noExtra, "No extra dowels (the default; kept for older scripts)");
    cmd->add_flag("--no-vault", a->noVault, "No scalp dowels over the vault");
    cmd->add_flag("--anisotropic", a->anisotropic, "Per-axis scale when aligning the template");
    cmd->callback([&run, a] { run = [a] { return runReconstruct(*a); }; });
}

}  // namespace likeness::cli

// `likeness reconstruct`: a skull and its dowels in, one face per depth set out (seed 002, "Facial
// Reconstruction"; --method template-free: seed 000's network method; --method cylinder: seed 001's
// cylinder projection). With no arguments it reconstructs
// the sample case: the CGAL sample skull with Rhine's 32 dowels, the three Rhine American Caucasian male
// builds, one glTF scene and a report.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "cli/commands.h"
#include "cli/sample_directory.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/log.h"
#include "core/sha256.h"
#include "core/stopwatch.h"
#include "forensic/assets_directory.h"
#include "forensic/cylinder_method.h"
#include "forensic/depth_lookup.h"
#include "forensic/dowel_file.h"
#include "forensic/dowel_mesh.h"
#include "forensic/dowel_placement.h"
#include "forensic/landmark_catalogue.h"
#include "forensic/reconstructor.h"
#include "forensic/template_free.h"
#include "forensic/template_head.h"
#include "forensic/tissue_depth_library.h"
#include "mesh/gltf_writer.h"
#include "mesh/mesh_reader.h"
#include "mesh/mesh_writer.h"

namespace likeness::cli {
namespace {

namespace fs = std::filesystem;

struct ReconstructArgs {
    std::string skull;
    std::string dowels;
    std::string table = "rhine:american-caucasian:male:normal";
    std::vector<std::string> variants;
    std::vector<std::string> tables;
    std::vector<std::string> csv;
    std::string templatePath;
    std::string fill = "none";
    std::string method = "hspline";  // hspline, template-free or cylinder
    std::string network;             // template-free: reference network (default: the catalogue's)
    forensic::TemplateFreeOptions templateFree;
    std::string out;
    std::string report;
    bool extra = false, noExtra = false;
    bool noVault = false;
    bool anisotropic = false;
};

struct DepthSet {
    std::string name;  // variant label used in node and file names
    std::string tableId;
    forensic::DepthLookup lookup;
    std::vector<double> depths;         // per dowel, mm
    std::vector<std::string> sources;   // per dowel: "file" or the table id it came from
    std::vector<std::optional<int>> n;  // per dowel, the table cell's N
};

Json vec(const Vec3& v) {
    return vec3ToJson(v);
}

// Writes the faces by the extension of `out`: a glTF scene (skull, a face per variant, the first variant's
// dowels), one mesh, or one mesh per variant named <out>-<variant>. Returns the paths written.
std::vector<std::string> writeFaces(const std::string& out, const forensic::SkullModel& skull,
                                    const std::vector<DepthSet>& sets,
                                    const std::vector<const mesh::TriangleMesh*>& faces,
                                    const std::vector<forensic::Dowel>& dowels, const std::vector<Vec3>& firstTips) {
    const std::string ext = fs::path(out).extension().string();
    std::vector<std::string> written;
    if (ext == ".glb" || ext == ".gltf") {
        std::vector<mesh::NamedMesh> scene;
        scene.push_back({"skull", skull.mesh()});
        for (std::size_t k = 0; k < sets.size(); ++k) scene.push_back({"face-" + sets[k].name, *faces[k]});
        std::vector<Vec3> bases;
        for (const forensic::Dowel& d : dowels) bases.push_back(d.position);
        std::vector<Vec3> tips(firstTips.begin(), firstTips.begin() + static_cast<std::ptrdiff_t>(bases.size()));
        scene.push_back({"dowels", forensic::dowelMesh(bases, tips)});
        mesh::writeGltfScene(out, scene);
        written.push_back(out);
    } else if (sets.size() == 1) {
        mesh::writeMesh(out, *faces[0]);
        written.push_back(out);
    } else {
        const fs::path p(out);
        for (std::size_t k = 0; k < sets.size(); ++k) {
            const std::string path = (p.parent_path() / (p.stem().string() + "-" + sets[k].name + ext)).string();
            mesh::writeMesh(path, *faces[k]);
            written.push_back(path);
        }
    }
    return written;
}

std::string reportPathFor(const ReconstructArgs& a) {
    return a.report.empty() ? (fs::path(a.out).replace_extension("").string() + "-report.json") : a.report;
}

// The report's opening: format, method and the inputs with their digests.
Json reportHead(const ReconstructArgs& a) {
    Json report{{"format", "likeness-reconstruction-report/1"}, {"units", "mm"}, {"method", a.method}};
    report["inputs"] = {{"skull", {{"path", a.skull}, {"sha256", sha256File(a.skull)}}},
                        {"dowels", {{"path", a.dowels}, {"sha256", sha256File(a.dowels)}}}};
    if (a.method == "hspline")
        report["inputs"]["template"] = {{"path", a.templatePath}, {"sha256", sha256File(a.templatePath)}};
    Json csvs = Json::array();
    for (const std::string& path : a.csv) csvs.push_back({{"path", path}, {"sha256", sha256File(path)}});
    report["inputs"]["user_tables"] = csvs;
    return report;
}

// Dowel i's depth in one set: depth, where it came from and the table cell's N.
Json depthJson(const DepthSet& set, std::size_t i) {
    Json v{{"depth_mm", set.depths[i]}, {"source", set.sources[i]}};
    if (set.n[i]) v["n"] = *set.n[i];
    return v;
}

// A dowel as placed: name, base, direction and how far its base was snapped onto the skull.
Json dowelJson(const forensic::Dowel& d, double snapMm) {
    return {{"name", d.name}, {"position", vec(d.position)}, {"direction", vec(d.direction)}, {"snap_mm", snapMm}};
}

Json fillsJson(const DepthSet& set) {
    Json fills = Json::array();
    for (const forensic::DepthFill& f : set.lookup.fills)
        fills.push_back(
            {{"landmark", f.landmark}, {"from", f.fromTableId}, {"depth_mm", f.depthMm}, {"reason", f.reason}});
    return fills;
}

// Every dowel as placed, with its depth in each set.
Json dowelsJson(const forensic::DowelSet& dowels, const std::vector<DepthSet>& sets,
                const forensic::PlacementReport& placed) {
    Json list = Json::array();
    for (std::size_t i = 0; i < dowels.dowels.size(); ++i) {
        Json e = dowelJson(dowels.dowels[i], placed.snapDistanceMm[i]);
        Json per = Json::object();
        for (const DepthSet& set : sets) per[set.name] = depthJson(set, i);
        e["variants"] = per;
        list.push_back(e);
    }
    return list;
}

// A variant's entry: its name, table and fills; the caller adds its figures.
Json variantJson(const ReconstructArgs& a, const DepthSet& set) {
    return {{"name", set.name}, {"table", set.tableId}, {"fill_policy", a.fill}, {"fills", fillsJson(set)}};
}

// Writes the report with the outputs and the total time, and says what was written.
int finishReport(Json& report, const std::string& reportPath, const std::vector<std::string>& written,
                 const Stopwatch& total) {
    report["total_ms"] = total.elapsedMs();
    report["outputs"] = written;
    writeJsonFile(reportPath, report);
    for (const std::string& w : written) std::printf("wrote %s\n", w.c_str());
    std::printf("wrote %s (%.0f ms in all)\n", reportPath.c_str(), total.elapsedMs());
    return 0;
}

// --method template-free (seed 000, section IV): the skin from the dowels and the reference network alone.
int runTemplateFree(const ReconstructArgs& a, const forensic::SkullModel& skull, const forensic::DowelSet& dowels,
                    const std::string& catalogueName, const std::vector<DepthSet>& sets,
                    const forensic::PlacementReport& placed, const Stopwatch& total) {
    const forensic::ReferenceNetwork network =
        a.network.empty() ? forensic::loadReferenceNetwork(forensic::assetsDirectory(), catalogueName)
                          : forensic::readReferenceNetwork(a.network);
    const forensic::TemplateFreeReconstructor recon(skull, dowels.dowels, network, a.templateFree);
    const forensic::TemplateFreeReport& r = recon.report();
    std::printf(
        "reconstruct (template-free): %d network triangles (%zu dropped), LOD %d: %d edge + %d interior points, "
        "%d projected, %d rejected by d_max %.1f mm (%d holes, %d filled); set-up %.1f ms\n",
        r.networkTriangles, r.droppedTriangles.size(), a.templateFree.levelOfDetail, r.edgePoints, r.interiorPoints,
        r.projected, r.rejected, a.templateFree.maxProjectionMm, r.holes, r.filled, r.setupMs);
    std::vector<forensic::TemplateFreeVariant> variants;
    for (const DepthSet& set : sets) {
        variants.push_back(recon.reconstruct(set.depths));
        std::printf("  %-12s %-42s %zu faces, %.1f ms\n", set.name.c_str(), set.tableId.c_str(),
                    variants.back().mesh.faceCount(), variants.back().ms);
    }
    std::vector<const mesh::TriangleMesh*> faces;
    for (const auto& v : variants) faces.push_back(&v.mesh);
    const std::vector<std::string> written = writeFaces(a.out, skull, sets, faces, dowels.dowels, variants[0].tips);

    Json report = reportHead(a);
    report["inputs"]["network"] = {{"path", network.file}, {"sha256", sha256File(network.file)}};
    report["template_free"] = {{"level_of_detail", a.templateFree.levelOfDetail},
                               {"d_max_mm", a.templateFree.maxProjectionMm},
                               {"d_max_out_mm", std::max(a.templateFree.maxProjectionMm, a.templateFree.maxOutwardMm)},
                               {"fill_holes", a.templateFree.fillHoles},
                               {"network_triangles", r.networkTriangles},
                               {"dropped_triangles", r.droppedTriangles},
                               {"flipped_network", r.flippedNetwork},
                               {"landmarks", r.landmarks},
                               {"edge_points", r.edgePoints},
                               {"interior_points", r.interiorPoints},
                               {"projected", r.projected},
                               {"rejected_d_max", r.rejected},
                               {"holes", r.holes},
                               {"filled", r.filled},
                               {"max_accepted_mm", r.maxAcceptedMm}};
    report["dowels"] = dowelsJson(dowels, sets, placed);
    Json variantList = Json::array();
    for (std::size_t k = 0; k < sets.size(); ++k) {
        Json v = variantJson(a, sets[k]);
        v["reconstruct_ms"] = variants[k].ms;
        v["faces"] = variants[k].mesh.faceCount();
        variantList.push_back(v);
    }
    report["variants"] = variantList;
    report["setup_ms"] = r.setupMs;
    return finishReport(report, reportPathFor(a), written, total);
}

// Seed 001's cylinder projection (forensic/cylinder_method.h) for every depth set: no template; the
// cylinder's axis stands in the skull's mid-sagittal plane, oriented by the named dowels.
int runCylinder(const ReconstructArgs& a, const forensic::SkullModel& skull, const forensic::DowelSet& dowels,
                const std::vector<DepthSet>& sets, const forensic::PlacementReport& placed, const Stopwatch& total) {
    const forensic::CylinderMethod method(skull, forensic::cylinderFrameFromDowels(skull.mesh(), dowels),
                                          dowels.dowels);
    const forensic::CylinderReport& r = method.report();
    std::printf(
        "reconstruct (cylinder): %zu dowels (%d left, %d right, %d midline); %d columns x %d rows (%d neck) + "
        "%d cap rings, radius %.0f mm; %d of %d rays met bone, %d holes filled; projection %.1f ms, fill %.1f ms\n",
        dowels.dowels.size(), r.leftDowels, r.rightDowels, r.midlineDowels, r.columns, r.rows, r.neckRows, r.capRings,
        r.radiusMm, r.hits, r.headVertices, r.holesFilled, r.projectMs, r.fillMs);
    std::vector<forensic::CylinderVariant> variants;
    std::vector<const mesh::TriangleMesh*> faces;
    for (const DepthSet& set : sets) {
        variants.push_back(method.reconstruct(set.depths));
        std::printf("  %-12s %-42s interpolate %.1f ms%s\n", set.name.c_str(), set.tableId.c_str(),
                    variants.back().interpolateMs,
                    set.lookup.fills.empty()
                        ? ""
                        : (", " + std::to_string(set.lookup.fills.size()) + " depths filled").c_str());
    }
    for (const forensic::CylinderVariant& v : variants) faces.push_back(&v.mesh);
    const std::vector<std::string> written = writeFaces(a.out, skull, sets, faces, dowels.dowels, variants[0].tips);

    Json report = reportHead(a);
    const forensic::CylinderFrame& f = method.frame();
    report["cylinder"] = {{"axis_origin", vec(f.origin)},
                          {"up", vec(f.up)},
                          {"anterior", vec(f.anterior)},
                          {"radius_mm", r.radiusMm},
                          {"columns", r.columns},
                          {"rows", r.rows},
                          {"neck_rows", r.neckRows},
                          {"cap_rings", r.capRings},
                          {"head_vertices", r.headVertices},
                          {"hits", r.hits},
                          {"holes_filled", r.holesFilled},
                          {"outline_filled", r.outlineFilled},
                          {"dowels_left", r.leftDowels},
                          {"dowels_right", r.rightDowels},
                          {"dowels_midline", r.midlineDowels},
                          {"projection_ms", r.projectMs},
                          {"fill_ms", r.fillMs}};
    report["dowels"] = dowelsJson(dowels, sets, placed);
    Json variantList = Json::array();
    for (std::size_t k = 0; k < sets.size(); ++k) {
        Json v = variantJson(a, sets[k]);
        v["interpolate_ms"] = variants[k].interpolateMs;
        v["faces"] = variants[k].mesh.faceCount();
        variantList.push_back(v);
    }
    report["variants"] = variantList;
    return finishReport(report, reportPathFor(a), written, total);
}

int runReconstruct(ReconstructArgs a) {
    Stopwatch total;
    const std::string sample = sampleDirectory();
    const std::string assets = forensic::assetsDirectory();
    if (a.skull.empty()) a.skull = sample + "/skull.ply";
    if (a.dowels.empty()) a.dowels = assets + "/cases/cgal-skull/dowels.json";
    if (a.templatePath.empty()) a.templatePath = sample + "/template.json";
    if (a.out.empty()) a.out = sample + "/reconstruction.glb";
    if (a.variants.empty() && a.tables.empty()) a.variants = {"emaciated", "normal", "obese"};

    // Depth tables first: an unknown id fails before any heavy work.
    forensic::TissueDepthLibrary library = forensic::TissueDepthLibrary::loadDirectory(assets + "/tissue-depth");
    for (const std::string& path : a.csv) library.addFile(path);
    std::vector<std::string> ids = a.tables;
    if (ids.empty())
        for (const std::string& v : a.variants) ids.push_back(forensic::tableIdWithGroup(a.table, v));
    for (const std::string& id : ids) library.resolve(id);
    const forensic::FillPolicy fill = forensic::parseFillPolicy(a.fill);
    std::vector<std::string> needed{a.skull};
    if (a.method == "hspline") needed.push_back(a.templatePath);
    for (const std::string& path : needed)
        if (!fs::exists(path))
            throw Error(path +
                        ": not found (the sample case is prepared by tools/setup.sh; or pass --skull/--template)");

    // Inputs.
    forensic::DowelSet dowels = forensic::readDowelFile(a.dowels);
    mesh::ReadOptions readOptions;
    readOptions.expectSkull = true;
    const forensic::SkullModel skull(mesh::readMesh(a.skull, readOptions));
    forensic::PlacementOptions placement;
    placement.context = a.dowels;
    const forensic::PlacementReport placed = forensic::placeDowels(skull, dowels, placement);

    const std::string catalogueName = dowels.landmarkSet.empty() ? "rhine" : dowels.landmarkSet;
    const forensic::LandmarkCatalogue catalogue = forensic::loadLandmarkCatalogue(assets, catalogueName);
    forensic::DepthLookupOptions lookupOptions;
    lookupOptions.fill = fill;
    lookupOptions.catalogue = &catalogue;
    std::vector<DepthSet> sets;
    for (const std::string& id : ids) {
        DepthSet set;
        set.tableId = library.resolve(id).id();
        set.name = forensic::tableLabel(id);
        for (const DepthSet& other : sets)
            if (other.name == set.name) set.name = id;  // two tables with the same group: use the id
        std::vector<std::string> names;
        for (const forensic::Dowel& d : dowels.dowels)
            if (!d.depthMm) {
                if (d.name.empty()) throw Error(a.dowels + ": an unnamed dowel has no depth_mm");
                names.push_back(d.name);
            }
        set.lookup = forensic::lookupDepths(library, set.tableId, names, lookupOptions);
        std::size_t next = 0;
        for (const forensic::Dowel& d : dowels.dowels) {
            if (d.depthMm) {
                set.depths.push_back(*d.depthMm);
                set.sources.push_back("dowel file");
                set.n.push_back(std::nullopt);
            } else {
                const forensic::LandmarkDepth& ld = set.lookup.depths[next++];
                set.depths.push_back(ld.depthMm);
                set.sources.push_back(ld.tableId);
                set.n.push_back(ld.n);
            }
        }
        sets.push_back(std::move(set));
    }

    // Validation with the first set's depths; the dowels are still used.
    {
        forensic::DowelSet withDepths = dowels;
        for (std::size_t i = 0; i < withDepths.dowels.size(); ++i) withDepths.dowels[i].depthMm = sets[0].depths[i];
        for (const forensic::PlacementIssue& issue : forensic::validateDowels(skull, withDepths, placement))
            logWarning(a.dowels + ": " + issue.message);
    }
    if (a.method == "cylinder") return runCylinder(a, skull, dowels, sets, placed, total);
    if (a.method == "template-free") return runTemplateFree(a, skull, dowels, catalogueName, sets, placed, total);

    const forensic::TemplateHead head = forensic::readTemplate(a.templatePath);
    std::map<std::string, Vec2> landmarkUv;
    for (const forensic::TemplateLandmark& l : head.landmarks) landmarkUv[l.name] = l.uv;
    forensic::ReconstructionOptions options;
    options.extraDowels = a.extra && !a.noExtra;
    options.vaultDowels = !a.noVault;
    options.alignment.anisotropic = a.anisotropic;
    forensic::Reconstructor recon(head.surface, landmarkUv, skull, dowels.dowels, sets[0].depths, options);
    const forensic::AlignmentResult& al = recon.alignment();
    char extras[160] = "";
    if (options.extraDowels)
        std::snprintf(extras, sizeof extras, " + %zu extra dowels (%d candidates, %d over no bone, %d turned away)",
                      recon.extraDowels().size(), recon.extraReport().candidates, recon.extraReport().droppedNoBone,
                      recon.extraReport().droppedTurned);
    std::printf(
        "reconstruct: %zu dowels (%d named in the template)%s + %zu vault dowels%s; %d tangent planes dropped; "
        "alignment rms %.2f mm named, %.2f mm all; set-up %.1f ms\n",
        dowels.dowels.size(), al.namedPairs, extras, recon.vaultDowels().size(),
        options.extraDowels ? "" : " (no extra dowels: --extra adds them)", recon.droppedTangents(), al.rmsNamedMm,
        al.rmsAllMm, recon.setupMs());
    if (!recon.reassociated().empty()) {
        std::string names;
        for (const std::string& n : recon.reassociated()) names += (names.empty() ? "" : ", ") + n;
        std::printf("  landmark more than %.0f mm from its tip, associated along the dowel: %s\n",
                    options.maxLandmarkDistanceMm, names.c_str());
    }

    std::vector<forensic::Variant> variants;
    for (const DepthSet& set : sets) {
        forensic::Variant v = recon.reconstruct(set.depths);
        double maxTip = 0, maxAngle = 0;
        for (std::size_t i = 0; i < dowels.dowels.size(); ++i) {
            maxTip = std::max(maxTip, v.fit.residuals[i].distance);
            maxAngle = std::max(maxAngle, v.fit.residuals[i].normalAngleDeg);
        }
        std::printf("  %-12s %-42s tips max %.3f mm, normals max %.2f deg, fit %.1f ms, tessellate %.1f ms%s\n",
                    set.name.c_str(), set.tableId.c_str(), maxTip, maxAngle, v.fitMs, v.tessellateMs,
                    set.lookup.fills.empty()
                        ? ""
                        : (", " + std::to_string(set.lookup.fills.size()) + " depths filled").c_str());
        variants.push_back(std::move(v));
    }

    // Output by extension.
    std::vector<const mesh::TriangleMesh*> faces;
    for (const forensic::Variant& v : variants) faces.push_back(&v.mesh);
    const std::vector<std::string> written = writeFaces(a.out, skull, sets, faces, dowels.dowels, variants[0].tips);

    // Report.
    const std::string reportPath = reportPathFor(a);
    Json report = reportHead(a);
    report["plan"] = recon.plan().describe();
    report["extra_dowels"] = {{"count", recon.extraDowels().size()},
                              {"candidates", recon.extraReport().candidates},
                              {"dropped_no_bone", recon.extraReport().droppedNoBone},
                              {"dropped_turned", recon.extraReport().droppedTurned}};
    report["vault_dowels"] = {{"count", recon.vaultDowels().size()},
                              {"candidates", recon.vaultReport().candidates},
                              {"dropped_no_bone", recon.vaultReport().droppedNoBone},
                              {"dropped_turned", recon.vaultReport().droppedTurned}};
    report["tangent_planes_dropped"] = recon.droppedTangents();
    report["associated_along_line"] = recon.reassociated();
    Json rotation = Json::array();
    for (int r = 0; r < 3; ++r)
        rotation.push_back({al.transform.rotation(r, 0), al.transform.rotation(r, 1), al.transform.rotation(r, 2)});
    report["alignment"] = {{"rotation", rotation},
                           {"scale", vec(al.transform.scale)},
                           {"translation", vec(al.transform.translation)},
                           {"named_pairs", al.namedPairs},
                           {"iterations", al.iterations},
                           {"rms_named_mm", al.rmsNamedMm},
                           {"rms_all_mm", al.rmsAllMm}};
    Json dowelList = Json::array();
    for (std::size_t i = 0; i < dowels.dowels.size(); ++i) {
        const forensic::Dowel& d = dowels.dowels[i];
        Json e = dowelJson(d, placed.snapDistanceMm[i]);
        e["uv"] = {recon.parameters()[i].x(), recon.parameters()[i].y()};
        Json per = Json::object();
        for (std::size_t k = 0; k < sets.size(); ++k) {
            Json v = depthJson(sets[k], i);
            v["residual_mm"] = variants[k].fit.residuals[i].distance;
            v["normal_angle_deg"] = variants[k].fit.residuals[i].normalAngleDeg;
            per[sets[k].name] = v;
        }
        e["variants"] = per;
        dowelList.push_back(e);
    }
    report["dowels"] = dowelList;
    Json variantList = Json::array();
    for (std::size_t k = 0; k < sets.size(); ++k) {
        Json v = variantJson(a, sets[k]);
        v["converged"] = variants[k].fit.converged;
        v["iterations"] = variants[k].fit.iterations;
        v["fit_ms"] = variants[k].fitMs;
        v["tessellate_ms"] = variants[k].tessellateMs;
        v["faces"] = variants[k].mesh.faceCount();
        variantList.push_back(v);
    }
    report["variants"] = variantList;
    report["setup_ms"] = recon.setupMs();
    return finishReport(report, reportPath, written, total);
}

}  // namespace

void addReconstructCommand(CLI::App& app, Runner& run) {
    auto a = std::make_shared<ReconstructArgs>();
    CLI::App* cmd = app.add_subcommand(
        "reconstruct",
        "Reconstruct the face over a skull's dowels (template fit or cylinder projection), one face per depth set "
        "(default: the sample case)");
    cmd->add_option("--skull", a->skull, "Skull mesh, mm (default: the sample skull)");
    cmd->add_option("--dowels", a->dowels, "Dowel file, likeness-dowels/1 (default: the sample case's)");
    cmd->add_option("--table", a->table, "Depth table id; --variants replaces its last part")->capture_default_str();
    auto* variants =
        cmd->add_option("--variants", a->variants, "Builds or age groups of --table, e.g. emaciated,normal,obese")
            ->delimiter(',');
    cmd->add_option("--tables", a->tables, "Explicit table ids, one face each")->delimiter(',')->excludes(variants);
    cmd->add_option("--csv", a->csv, "Extra depth table CSV (same columns); repeatable")->check(CLI::ExistingFile);
    cmd->add_option("--template", a->templatePath, "Template head, likeness-template/1 (default: the sample's)");
    cmd->add_option("--method", a->method,
                    "hspline (fit the template head), template-free (seed 000's landmark network) or cylinder "
                    "(seed 001's projection)")
        ->check(CLI::IsMember({"hspline", "template-free", "cylinder"}))
        ->capture_default_str();
    cmd->add_option("--network", a->network, "template-free: reference network JSON (default: the catalogue's)");
    cmd->add_option("--lod", a->templateFree.levelOfDetail, "template-free: segments per network edge")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    cmd->add_option("--d-max", a->templateFree.maxProjectionMm, "template-free: projection distance limit, mm")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--d-max-out", a->templateFree.maxOutwardMm,
                    "template-free: limit for bone outside the network, mm (default: --d-max)");
    cmd->add_flag(
        "--no-fill", [a](std::int64_t) { a->templateFree.fillHoles = false; },
        "template-free: leave the points beyond --d-max out (holes) instead of filling them");
    cmd->add_option("--fill", a->fill, "Missing depths: none, nearest-build, nearest-age-group")->capture_default_str();
    cmd->add_option("--out", a->out, "Output: .glb/.gltf scene, or .ply/.obj/.stl face(s)");
    cmd->add_option("--report", a->report, "Report JSON (default: <out>-report.json)");
    cmd->add_flag("--extra", a->extra,
                  "Extra dowels between the standard ones (seed 000's interpolated points; off by default: they "
                  "made the face worse on both test cases)");
    cmd->add_flag("--no-extra", a->noExtra, "No extra dowels (the default; kept for older scripts)");
    cmd->add_flag("--no-vault", a->noVault, "No scalp dowels over the vault");
    cmd->add_flag("--anisotropic", a->anisotropic, "Per-axis scale when aligning the template");
    cmd->callback([&run, a] { run = [a] { return runReconstruct(*a); }; });
}

}  // namespace likeness::cli

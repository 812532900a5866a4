// likeness_bench_accuracy: how close reconstructions come to the true skin.
//
// Cases (read in place from ../shared/data): mean-skull-skin (skull and registered skin, mm) and cthead
// (skull and skin from the segmentation, thresholds 1300 / 600; see the frame below). On each skull the 32 Rhine dowels are
// placed by the automatic placement (placeRhineDowels; cthead first turned into the anatomical frame by
// the rotation below), directions the stable skull normal. Depths: (a) "oracle", measured on the true
// skin along each dowel (first hit of the ray from the base); (b) Rhine American Caucasian male normal.
// Each is reconstructed with the default template (assets/templates/ict-head.json, its identity modes fitted
// first: the statistical prior) with and without extra dowels, with the ICT mean alone (no prior) and with
// CGAL's head (build/sample/template.json), and compared with the naive baseline (the skull offset along its normals by the inverse-distance
// interpolated depths), with the template-free method of seed 000 (assets/networks/rhine.json, default
// options) and with the cylinder method of seed 001 (default options). Figures: `likeness eval` on the face
// region of the dowels (outer surfaces only), then a second table of every method's symmetric mean by
// sub-region.
// Targets: oracle on mean-skull-skin — symmetric mean <= 1.5 mm and >= 85 % of the face within 2.5 mm in
// both directions; the H-spline better than the baseline in both cases.
//
// Usage: likeness_bench_accuracy [--data DIR] [--template T.json] [--cgal T.json] [--meshes OUTDIR]  (--meshes: also write each reconstruction as PLY)
#include <cstdio>
#include <cstring>
#include <functional>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "accuracy_cases.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "forensic/assets_directory.h"
#include "methods/cylinder_frame.h"
#include "methods/cylinder_method.h"
#include "forensic/depth_lookup.h"
#include "forensic/dowel_placement.h"
#include "evaluation/evaluation.h"
#include "evaluation/naive_offset.h"
#include "methods/reconstructor.h"
#include "forensic/reference_network.h"
#include "forensic/rhine_placement.h"
#include "methods/template_free.h"
#include "methods/template_head.h"
#include "forensic/tissue_depth_library.h"
#include "mesh/mesh_reader.h"
#include "mesh/mesh_writer.h"
#include "volume/read_volume.h"
#include "volume/tissue_surface.h"
#include "reconstruction/make_method.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;
using namespace likeness::evaluation;

namespace {

struct Case {
    std::string name;
    mesh::TriangleMesh skull, skin;
    RhinePlacementOptions placement;
};

struct Row {
    std::string caseName, depths, method;
    Evaluation eval;
    double ms = 0;
};

std::vector<Row> printed;  // every row, for the sub-region table

void printRow(const Row& r) {
    printed.push_back(r);
    const RegionEvaluation& f = r.eval.regions[0];
    std::printf("| %s | %s | %s | %.2f | %.2f | %.1f %% | %.2f | %.1f %% | %.2f | %.0f |\n", r.caseName.c_str(),
                r.depths.c_str(), r.method.c_str(), f.symmetricMean, f.truthToReconstruction.meanAbsolute,
                100 * f.truthToReconstruction.within2_5mm, f.reconstructionToTruth.meanAbsolute,
                100 * f.reconstructionToTruth.within2_5mm, f.truthToReconstruction.signedMean, r.ms);
}

}  // namespace

int main(int argc, char** argv) {
    std::string data = std::string(LIKENESS_BENCH_SOURCE_DIR) + "/../shared/data";
    std::string templatePath = std::string(LIKENESS_BENCH_SOURCE_DIR) + "/assets/templates/ict-head.json";
    std::string cgalPath = LIKENESS_BENCH_SAMPLE_DIR "/template.json";
    std::string meshDir;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--data")) data = argv[i + 1];
        else if (!std::strcmp(argv[i], "--template")) templatePath = argv[i + 1];
        else if (!std::strcmp(argv[i], "--cgal")) cgalPath = argv[i + 1];
        else if (!std::strcmp(argv[i], "--meshes")) meshDir = argv[i + 1];
    }
    try {
        const TemplateHead head = readTemplate(templatePath);
        const TemplateHead cgal = readTemplate(cgalPath);
        const std::string assets = assetsDirectory();
        const TissueDepthLibrary library = TissueDepthLibrary::loadDirectory(assets + "/tissue-depth");
        const LandmarkCatalogue catalogue = loadLandmarkCatalogue(assets, "rhine");
        const ReferenceNetwork network = loadReferenceNetwork(assets, "rhine");

        std::vector<Case> cases;
        {
            Case c;
            c.name = "mean-skull-skin";
            c.skull = mesh::readMesh(data + "/mean-skull-skin/skull.obj");
            c.skin = mesh::readMesh(data + "/mean-skull-skin/skin.obj");
            cases.push_back(std::move(c));
        }
        {
            Case c;
            c.name = "cthead";
            const volume::Volume ct = volume::readVolume(data + "/cthead/CThead.nhdr");
            c.skull = volume::extractBoneSurface(ct, {1300.0}).mesh;
            c.skin = volume::extractSkinSurface(ct, {600.0}).mesh;
            // cthead's grid: slice 1 is the vertex (superior = -z), row 0 the face (anterior = -y); taken
            // as a proper (unmirrored) scan, the subject's left is then -x.
            c.placement.rotation = (Mat3() << -1, 0, 0, 0, 0, -1, 0, -1, 0).finished();
            cases.push_back(std::move(c));
        }

        std::printf("# likeness_bench_accuracy — face region of the dowels, 1 mm sampling; template %s (%d modes), "
                    "cgal %s\n\n",
                    templatePath.c_str(), head.modes ? head.modes->count() : 0, cgalPath.c_str());
        std::printf("| case | depths | method | symmetric mean (mm) | truth→recon mean (mm) | within 2.5 mm | "
                    "recon→truth mean (mm) | within 2.5 mm | signed mean (mm) | time (ms) |\n");
        std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
        for (Case& c : cases) {
            const SkullModel skull(c.skull);
            RhinePlacementReport placementReport;
            DowelSet dowels = placeRhineDowels(skull, c.placement, &placementReport);
            placeDowels(skull, dowels);
            const raycast::RayScene skinScene(c.skin);
            std::vector<FaceLandmark> landmarks;
            for (const Dowel& d : dowels.dowels) landmarks.push_back({d.name, d.position});
            const FaceRegion region(landmarks);
            std::vector<std::string> names;
            for (const Dowel& d : dowels.dowels) names.push_back(d.name);
            DepthLookupOptions lookupOptions;
            lookupOptions.catalogue = &catalogue;
            const DepthLookup rhine = lookupDepths(library, "rhine:american-caucasian:male:normal", names, lookupOptions);
            std::vector<double> rhineDepths;
            for (const LandmarkDepth& ld : rhine.depths) rhineDepths.push_back(ld.depthMm);
            const std::vector<std::pair<std::string, std::vector<double>>> sources{
                {"oracle", bench::oracleDepths(skinScene, dowels)}, {"rhine male normal", rhineDepths}};
            // Every method through the case layer (reconstruction::makeMethod), as the CLI and the studio run it.
            reconstruction::Case methodCase;
            methodCase.skull = std::shared_ptr<const SkullModel>(std::shared_ptr<void>(), &skull);  // not owned
            methodCase.dowels = dowels;
            methodCase.templateHead = std::shared_ptr<const TemplateHead>(std::shared_ptr<void>(), &head);
            methodCase.networkPath = network.file;
            const auto reconstructWith = [&](Method method, bool extras, const std::vector<double>& depths,
                                             const TemplateHead* with = nullptr, const char* prior = "modes") {
                methodCase.method = method;
                methodCase.templateHead =
                    std::shared_ptr<const TemplateHead>(std::shared_ptr<void>(), with ? with : &head);
                methodCase.prior = prior;
                methodCase.hspline.extraDowels = extras;
                methodCase.variants = {reconstruction::DepthVariant{}};
                methodCase.variants[0].depths = depths;
                return reconstruction::makeMethod(methodCase)->face(depths);
            };
            for (const auto& [sourceName, depths] : sources) {
                const std::string stem = meshDir + "/" + c.name + "-" + (sourceName == "oracle" ? "oracle" : "rhine");
                for (bool extras : {false, true}) {
                    Stopwatch clock;
                    const MethodFace v = reconstructWith(Method::HSpline, extras, depths);
                    Row row{c.name, sourceName, extras ? "H-spline + extras" : "H-spline", {}, clock.elapsedMs()};
                    row.eval = evaluateReconstruction(v.mesh, c.skin, &region);
                    printRow(row);
                    if (!meshDir.empty()) mesh::writeMesh(stem + (extras ? "-extras" : "") + ".ply", v.mesh);
                }
                // The template library: the ICT mean alone (no prior) and CGAL's head.
                for (const auto& [label, with, prior] :
                     {std::tuple{"H-spline, ICT mean, no prior", &head, "none"},
                      std::tuple{"H-spline, CGAL head", &cgal, "none"}}) {
                    Stopwatch clock;
                    const MethodFace v = reconstructWith(Method::HSpline, false, depths, with, prior);
                    Row row{c.name, sourceName, label, {}, clock.elapsedMs()};
                    row.eval = evaluateReconstruction(v.mesh, c.skin, &region);
                    printRow(row);
                }
                std::vector<OffsetDowel> offset;
                for (std::size_t i = 0; i < dowels.dowels.size(); ++i)
                    offset.push_back({dowels.dowels[i].position, depths[i]});
                Stopwatch clock;
                const NaiveOffsetResult naive = naiveOffsetReconstruction(c.skull, offset);
                Row row{c.name, sourceName, "naive offset", {}, clock.elapsedMs()};
                row.eval = evaluateReconstruction(naive.mesh, c.skin, &region);
                printRow(row);
                for (const auto& [method, label] : {std::pair{Method::TemplateFree, "template-free"},
                                                    std::pair{Method::Cylinder, "cylinder"}}) {
                    clock.restart();
                    const MethodFace face = reconstructWith(method, false, depths);
                    Row methodRow{c.name, sourceName, label, {}, clock.elapsedMs()};
                    methodRow.eval = evaluateReconstruction(face.mesh, c.skin, &region);
                    printRow(methodRow);
                    if (!meshDir.empty()) mesh::writeMesh(stem + "-" + label + ".ply", face.mesh);
                }
            }
            std::fflush(stdout);
            if (c.name != "mean-skull-skin") continue;

            // Incomplete skulls: the same skull without its mandible (faces below the occlusal plane of the
            // occlusal-line dowels, in front of the supraglenoid points less 15 mm, so the skull base stays) and, separately, with a 20 mm hole in the frontal bone (around the point
            // between supraglabella and frontal-eminence-l); dowels standing on removed bone are dropped, the
            // face region stays that of the whole skull.
            const Dowel& occlusalL = *dowels.find("occlusal-line-l");
            const Dowel& occlusalR = *dowels.find("occlusal-line-r");
            const double occlusalY = 0.5 * (occlusalL.position.y() + occlusalR.position.y());
            const double glenoidZ =
                0.5 * (dowels.find("supraglenoid-l")->position.z() + dowels.find("supraglenoid-r")->position.z());
            const Vec3 holeCentre = 0.5 * (dowels.find("supraglabella")->position + dowels.find("frontal-eminence-l")->position);
            const std::vector<std::pair<std::string, std::function<bool(const Vec3&)>>> damages{
                {"no mandible", [&](const Vec3& p) { return p.y() < occlusalY && p.z() > glenoidZ - 15.0; }},
                {"frontal hole", [&](const Vec3& p) { return (p - holeCentre).norm() < 20.0; }}};
            for (const auto& [damageName, removed] : damages) {
                mesh::TriangleMesh broken = c.skull;
                std::erase_if(broken.faces, [&](const Eigen::Vector3i& f) {
                    return removed((broken.positions[f[0]] + broken.positions[f[1]] + broken.positions[f[2]]) / 3.0);
                });
                const SkullModel damaged(broken);
                std::vector<Dowel> kept;
                std::vector<double> keptDepths;
                for (std::size_t i = 0; i < dowels.dowels.size(); ++i) {
                    // A dowel keeps its bone when the damaged skull still has a surface within 1 mm of its base.
                    if (removed(dowels.dowels[i].position) ||
                        damaged.scene().closestPoint(dowels.dowels[i].position).distance > 1.0)
                        continue;
                    kept.push_back(dowels.dowels[i]);
                    keptDepths.push_back(rhineDepths[i]);
                }
                Stopwatch clock;
                reconstruction::Case damagedCase = methodCase;
                damagedCase.skull = std::shared_ptr<const SkullModel>(std::shared_ptr<void>(), &damaged);
                damagedCase.dowels.dowels = kept;
                damagedCase.method = Method::HSpline;
                damagedCase.hspline = {};  // the default options: no extra dowels
                damagedCase.variants = {reconstruction::DepthVariant{}};
                damagedCase.variants[0].depths = keptDepths;
                const MethodFace v = reconstruction::makeMethod(damagedCase)->face(keptDepths);
                Row row{c.name + " (" + damageName + ", " + std::to_string(kept.size()) + " dowels)", "rhine male normal",
                        "H-spline", {}, clock.elapsedMs()};
                row.eval = evaluateReconstruction(v.mesh, c.skin, &region);
                printRow(row);
                if (!meshDir.empty())
                    mesh::writeMesh(meshDir + "/" + c.name + "-" + (damageName[0] == 'n' ? "no-mandible" : "frontal-hole") +
                                        ".ply",
                                    v.mesh);
            }
        }
        // Which method is best where: the symmetric mean of every sub-region.
        std::printf("\n# symmetric mean (mm) by sub-region\n\n| case | depths | method | face |");
        for (int k = 0; k < kFaceSubRegionCount; ++k)
            std::printf(" %s |", std::string(faceSubRegionName(static_cast<FaceSubRegion>(k))).c_str());
        std::printf("\n|---|---|---|---:|");
        for (int k = 0; k < kFaceSubRegionCount; ++k) std::printf("---:|");
        std::printf("\n");
        for (const Row& r : printed) {
            std::printf("| %s | %s | %s | %.2f |", r.caseName.c_str(), r.depths.c_str(), r.method.c_str(),
                        r.eval.regions[0].symmetricMean);
            for (int k = 0; k < kFaceSubRegionCount; ++k) {
                const std::string name(faceSubRegionName(static_cast<FaceSubRegion>(k)));
                const RegionEvaluation* sub = nullptr;
                for (const RegionEvaluation& e : r.eval.regions)
                    if (e.name == name) sub = &e;
                if (sub)
                    std::printf(" %.2f |", sub->symmetricMean);
                else
                    std::printf(" – |");
            }
            std::printf("\n");
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "likeness_bench_accuracy: %s\n", e.what());
        return 1;
    }
    return 0;
}

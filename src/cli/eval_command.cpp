// `likeness eval`: how far a reconstructed face is from the true skin, both ways, over the face region
// (forensic/evaluation.h), optionally against the naive "skull plus depths" baseline, with a heat map.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "core/error.h"
#include "core/output_set.h"
#include "core/json_file.h"
#include "evaluation/evaluation.h"
#include "evaluation/face_measures.h"
#include "evaluation/face_region.h"
#include "evaluation/heatmap.h"
#include "evaluation/naive_offset.h"
#include "evaluation/outer_surface.h"
#include "forensic/dowel_file.h"
#include "mesh/mesh_reader.h"
#include "mesh/mesh_writer.h"
#include "raycast/ray_scene.h"

namespace likeness::cli {
namespace {

struct EvalOptions {
    std::string recon;
    std::string truth;
    std::string skull;
    std::string dowels;
    std::string region;  // "face", "all", or empty: face when dowels are given
    std::string heatmap;
    std::string baselineOut;
    double spacing = 1.0;
    bool allSurfaces = false;
    bool json = false;
};

constexpr const char* kRule =
    "between beneath-chin and supraglabella (+/-15 mm), in front of the supraglenoid plane (+10 mm), "
    "within the zygomatic arches (+10 mm); sub-regions by nearest landmark";

void printRows(const evaluation::Evaluation& e) {
    std::printf("%-10s %-13s %9s %8s %8s %9s %8s %8s %8s %8s %9s %10s\n", "region", "direction", "area_cm2", "mean_mm",
                "rms_mm", "median_mm", "p95_mm", "max_mm", "<=2.5mm", "<=5mm", "signed_mm", "symmetric");
    const auto line = [](const char* region, const char* direction, const evaluation::DistanceStatistics& s,
                         const std::string& symmetric) {
        std::printf("%-10s %-13s %9.1f %8.3f %8.3f %9.3f %8.3f %8.3f %7.1f%% %7.1f%% %+9.3f %10s\n", region, direction,
                    s.area / 100.0, s.meanAbsolute, s.rms, s.median, s.p95, s.max, 100.0 * s.within2_5mm,
                    100.0 * s.within5mm, s.signedMean, symmetric.c_str());
    };
    for (const evaluation::RegionEvaluation& r : e.regions) {
        char symmetric[32];
        std::snprintf(symmetric, sizeof symmetric, "%.3f", r.symmetricMean);
        line(r.name.c_str(), "truth->recon", r.truthToReconstruction, symmetric);
        line("", "recon->truth", r.reconstructionToTruth, "");
    }
}

int runEval(const EvalOptions& o) {
    if (!(o.spacing > 0.0)) throw Error("--spacing must be positive");
    if (!o.heatmap.empty() && !(o.heatmap.size() > 4 && o.heatmap.ends_with(".ply")))
        throw Error(o.heatmap + ": the heat map is written as PLY (per-vertex colours); use a .ply name");
    const std::string regionMode = !o.region.empty() ? o.region : (o.dowels.empty() ? "all" : "face");
    if (regionMode == "face" && o.dowels.empty()) throw Error("--region face needs landmarks: give --dowels");
    if (!o.skull.empty() && o.dowels.empty()) throw Error("--skull needs --dowels with depths for the naive baseline");
    if (!o.baselineOut.empty() && o.skull.empty()) throw Error("--baseline-out needs --skull");

    OutputSet outputs({o.truth, o.recon, o.skull, o.dowels});
    const std::string stagedBaseline = o.baselineOut.empty() ? std::string() : outputs.stage(o.baselineOut);
    const std::string stagedHeatmap = o.heatmap.empty() ? std::string() : outputs.stage(o.heatmap);
    const mesh::TriangleMesh truth = mesh::readMesh(o.truth);
    const mesh::TriangleMesh recon = mesh::readMesh(o.recon);
    std::vector<forensic::Dowel> dowels;
    if (!o.dowels.empty()) dowels = forensic::readDowelFile(o.dowels).dowels;
    std::optional<evaluation::FaceRegion> region;
    if (regionMode == "face") {
        std::vector<evaluation::FaceLandmark> landmarks;
        for (const forensic::Dowel& d : dowels)
            if (!d.name.empty()) landmarks.push_back({d.name, d.position});
        region.emplace(landmarks, evaluation::FaceRegionOptions{}, o.dowels);
    }
    const evaluation::FaceRegion* regionPtr = region ? &*region : nullptr;

    evaluation::EvaluationOptions eo;
    eo.sampling.spacing = o.spacing;
    eo.truthName = o.truth;
    eo.reconstructionName = o.recon;
    eo.outerSurfacesOnly = !o.allSurfaces;
    const evaluation::Evaluation evaluation = evaluation::evaluateReconstruction(recon, truth, regionPtr, eo);

    std::optional<evaluation::Evaluation> baseline;
    std::size_t baselineDropped = 0;
    if (!o.skull.empty()) {
        const mesh::TriangleMesh skull = mesh::readMesh(o.skull);
        std::vector<evaluation::OffsetDowel> depths;
        for (const forensic::Dowel& d : dowels) {
            if (!d.depthMm)
                throw Error(o.dowels + ": dowel '" + (d.name.empty() ? std::string("(unnamed)") : d.name) +
                            "' has no depth_mm (the naive baseline for --skull needs every depth)");
            depths.push_back({d.position, *d.depthMm});
        }
        const evaluation::NaiveOffsetResult naive = evaluation::naiveOffsetReconstruction(skull, depths);
        baselineDropped = naive.droppedVertices;
        if (!o.baselineOut.empty()) mesh::writeMesh(stagedBaseline, naive.mesh);
        evaluation::EvaluationOptions bo = eo;
        bo.reconstructionName = "naive baseline from " + o.skull;
        baseline = evaluation::evaluateReconstruction(naive.mesh, truth, regionPtr, bo);
    }
    if (!o.heatmap.empty()) {
        const raycast::RayScene reconScene(o.allSurfaces ? recon : evaluation::outerSurface(recon, eo.outer));
        const mesh::TriangleMesh skin = o.allSurfaces ? truth : evaluation::outerSurface(truth, eo.outer);
        mesh::writeMesh(stagedHeatmap, evaluation::heatmapMesh(skin, reconScene, regionPtr));
    }
    outputs.commit();

    // Seed 000's Table I measures on the skull, the reconstruction and the truth.
    std::vector<evaluation::MeasureLandmark> measureLandmarks;
    for (const forensic::Dowel& d : dowels)
        if (!d.name.empty())
            measureLandmarks.push_back(
                {d.name, d.position, d.hasDirection ? std::optional(d.direction) : std::nullopt});
    std::vector<evaluation::FaceMeasure> measures;
    if (!measureLandmarks.empty()) {  // the faces' scenes only when there are landmarks to measure
        const raycast::RayScene reconFace(recon), truthFace(truth);
        const std::vector<const raycast::RayScene*> measuredFaces{&reconFace, &truthFace};
        measures = evaluation::tableOneMeasures(measureLandmarks, measuredFaces);
    }
    const auto measureMm = [](const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); };

    const std::string regionNote = region ? std::string("face, from the landmarks of ") + o.dowels + ": " + kRule
                                          : std::string("all: whole surfaces compared (") +
                                                (o.dowels.empty() ? "no landmarks given" : "--region all") + ")";
    if (o.json) {
        Json j = evaluation::evaluationToJson(evaluation);
        j["format"] = "likeness-eval/1";
        j["units"] = "mm";
        j["truth"] = o.truth;
        j["reconstruction"] = o.recon;
        j["region_rule"] = regionNote;
        j["sampling_mm"] = o.spacing;
        j["sign"] = "positive where the reconstruction lies outside the true skin";
        if (baseline) {
            Json b = evaluation::evaluationToJson(*baseline);
            b["skull"] = o.skull;
            b["dropped_inner_vertices"] = baselineDropped;
            j["naive_baseline"] = b;
        }
        if (!o.heatmap.empty()) j["heatmap"] = o.heatmap;
        Json measureList = Json::array();
        for (const evaluation::FaceMeasure& m : measures)
            measureList.push_back({{"name", m.name},
                                   {"from", m.from},
                                   {"to", m.to},
                                   {"skull_mm", m.skullMm},
                                   {"reconstruction_mm", measureMm(m.facesMm[0])},
                                   {"truth_mm", measureMm(m.facesMm[1])}});
        j["table_i_measures"] = measureList;
        std::printf("%s\n", j.dump(1).c_str());
        return 0;
    }
    std::printf("truth: %s (%zu triangles)\nreconstruction: %s (%zu triangles)\n", o.truth.c_str(), truth.faceCount(),
                o.recon.c_str(), recon.faceCount());
    std::printf("region: %s\n", regionNote.c_str());
    if (evaluation.truthOuter && evaluation.reconstructionOuter) {
        const evaluation::OuterSurfaceReport &t = *evaluation.truthOuter, &r = *evaluation.reconstructionOuter;
        std::printf(
            "outer surfaces (inner ones left out; --all-surfaces keeps them): truth %d of %d triangles, %.1f "
            "of %.1f cm²; reconstruction %d of %d triangles, %.1f of %.1f cm²\n",
            t.outerFaces, t.faces, t.outerArea / 100.0, t.area / 100.0, r.outerFaces, r.faces, r.outerArea / 100.0,
            r.area / 100.0);
    }
    std::printf("sampling: %.3g mm; signed > 0 where the reconstruction lies outside the true skin\n\n", o.spacing);
    printRows(evaluation);
    std::printf("\nsymmetric mean (%s): %.3f mm\n", evaluation.regions[0].name.c_str(),
                evaluation.regions[0].symmetricMean);
    if (baseline) {
        std::printf("\nnaive baseline (%s offset by inverse-distance depths, %zu inner vertices dropped):\n",
                    o.skull.c_str(), baselineDropped);
        printRows(*baseline);
        std::printf("\nsymmetric mean of the baseline (%s): %.3f mm\n", baseline->regions[0].name.c_str(),
                    baseline->regions[0].symmetricMean);
    }
    if (!measures.empty()) {
        std::printf(
            "\nseed 000's Table I measures (mm; on a face, each landmark's point on its dowel line, else the "
            "nearest):\n");
        const auto text = [](const std::optional<double>& v) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.1f", v.value_or(0.0));
            return v ? std::string(buf) : std::string("-");
        };
        for (const evaluation::FaceMeasure& m : measures)
            std::printf("  %-20s %s – %s: skull %.1f, reconstruction %s, truth %s\n", m.name.c_str(), m.from.c_str(),
                        m.to.c_str(), m.skullMm, text(m.facesMm[0]).c_str(), text(m.facesMm[1]).c_str());
    }
    if (!o.heatmap.empty()) std::printf("heat map: %s (+/-5 mm, red = reconstruction outside)\n", o.heatmap.c_str());
    return 0;
}

}  // namespace

void addEvalCommand(CLI::App& app, Runner& run) {
    auto o = std::make_shared<EvalOptions>();
    CLI::App* cmd = app.add_subcommand("eval", "Distances between a reconstructed face and the true skin, both ways");
    cmd->add_option("--recon", o->recon, "Reconstructed head mesh")->required();
    cmd->add_option("--truth", o->truth, "True skin surface mesh (same coordinates)")->required();
    cmd->add_option("--skull", o->skull, "Skull mesh: also evaluate the naive baseline (skull offset by the depths)");
    cmd->add_option("--dowels", o->dowels, "Dowel file (likeness-dowels/1): landmarks for the face region, depths");
    cmd->add_option("--region", o->region, "face (needs --dowels; the default with them) or all")
        ->check(CLI::IsMember({"face", "all"}));
    cmd->add_option("--heatmap", o->heatmap, "Write the truth coloured by signed distance (.ply)");
    cmd->add_option("--baseline-out", o->baselineOut, "With --skull: write the naive baseline mesh");
    cmd->add_option("--spacing", o->spacing, "Sample spacing on both surfaces, mm (default 1)");
    cmd->add_flag("--all-surfaces", o->allSurfaces,
                  "Compare every surface of both meshes, inner ones too (default: what one sees of each)");
    cmd->add_flag("--json", o->json, "Print the figures as JSON");
    cmd->callback([o, &run] { run = [o] { return runEval(*o); }; });
}

}  // namespace likeness::cli

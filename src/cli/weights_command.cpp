// `likeness weights transfer`: Transfer Weights (seed 002, "Auxiliary Tools"): a first approximation of
// a new mesh's growth weights from a painted, similar mesh, for editing in the studio.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "cli/commands.h"
#include "cli/progress.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "growth/growth_landmark_file.h"
#include "growth/growth_weights_file.h"
#include "growth/weight_transfer.h"
#include "mesh/mesh_reader.h"

namespace likeness::cli {
namespace {

struct TransferArgs {
    std::vector<std::string> from;  // mesh, weights
    std::string to;
    std::string out;
    std::string toLandmarks;
    double maxDistance = growth::TransferOptions{}.maxDistanceMm;
    bool rigid = false;
};

int runTransfer(const TransferArgs& a) {
    Stopwatch total;
    const std::string& fromMesh = a.from[0];
    const std::string& fromWeights = a.from[1];
    printProgress("weights transfer", 0, 3, "reading");
    const growth::GrowthWeights painted = growth::readGrowthWeights(fromWeights);
    std::map<std::string, int> toLandmarks;
    if (!a.toLandmarks.empty())
        for (const growth::GrowthLandmark& l : growth::readGrowthLandmarks(a.toLandmarks).landmarks)
            toLandmarks[l.name] = l.vertex;
    const mesh::TriangleMesh source = mesh::readMesh(fromMesh);
    const mesh::TriangleMesh target = mesh::readMesh(a.to);
    if (painted.vertexCount != source.vertexCount())
        throw Error(fromWeights + ": weights for " + std::to_string(painted.vertexCount) + " vertices, " + fromMesh +
                    " has " + std::to_string(source.vertexCount()));
    for (const auto& [name, v] : toLandmarks)
        if (v < 0 || static_cast<std::size_t>(v) >= target.vertexCount())
            throw Error(a.toLandmarks + ": landmark '" + name + "': vertex " + std::to_string(v) + " is outside " +
                        a.to + " (" + std::to_string(target.vertexCount()) + " vertices)");
    printProgress("weights transfer", 1, 3, "aligning and interpolating");
    growth::TransferOptions o;
    o.maxDistanceMm = a.maxDistance;
    o.allowScale = !a.rigid;
    const growth::TransferResult r = growth::transferWeights(source, painted, target, toLandmarks, o);
    printProgress("weights transfer", 2, 3, "writing");
    growth::writeGrowthWeights(a.out, r.weights, std::filesystem::path(a.to).filename().string());
    printProgress("weights transfer", 3, 3, "done");

    std::printf("painted: %s (%zu vertices), %s: %zu landmark layers\n", fromMesh.c_str(), source.vertexCount(),
                fromWeights.c_str(), painted.layers.size());
    std::printf("new mesh: %s (%zu vertices)\n", a.to.c_str(), target.vertexCount());
    std::printf("alignment: %s, %d landmark pairs%s, %d closest-point iterations, scale %.4f\n",
                a.rigid ? "rigid" : "similarity", r.landmarkPairs,
                r.landmarkPairs >= 3 ? "" : " (too few: centroids and sizes matched first)", r.iterations,
                r.transform.scale.x());
    if (r.landmarkPairs > 0) std::printf("landmark residual: %.3f mm RMS\n", r.landmarkRmsMm);
    std::printf("surface residual: %.3f mm RMS, %.3f mm max (new vertices to the painted mesh)\n", r.residualRmsMm,
                r.residualMaxMm);
    std::printf("coverage: %.2f %% of the new vertices within %.3g mm received weights\n", 100.0 * r.coverage,
                a.maxDistance);
    std::printf("wrote %s (total %.2f s)\n", a.out.c_str(), total.elapsedMs() / 1000.0);
    return 0;
}

}  // namespace

void addWeightsCommand(CLI::App& app, Runner& run) {
    CLI::App* group = app.add_subcommand("weights", "Growth weight layers");
    group->require_subcommand(1);
    auto a = std::make_shared<TransferArgs>();
    CLI::App* cmd =
        group->add_subcommand("transfer", "Transfer Weights: seed a new mesh's weights from a painted mesh");
    cmd->add_option("--from", a->from, "The painted mesh and its weights: MESH WEIGHTS")->required()->expected(2);
    cmd->add_option("--to", a->to, "The new mesh")->required();
    cmd->add_option("--out", a->out, "Weights for the new mesh (likeness-growth-weights/1)")->required();
    cmd->add_option("--to-landmarks", a->toLandmarks,
                    "Growth landmarks on the new mesh (likeness-growth-landmarks/1): pairs by name for the first fit");
    cmd->add_option("--max-distance", a->maxDistance,
                    "New vertices farther than this from the painted mesh get no weights, mm (default 10)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--rigid", a->rigid, "Align without scaling");
    cmd->callback([a, &run] { run = [a] { return runTransfer(*a); }; });
}

}  // namespace likeness::cli

// `likeness grow`: grows a skull mesh forwards or backwards in time with the landmark-driven model of
// seed 002 (equations 1-3): growth landmarks with their positions by age, painted or automatic weights,
// optionally target positions from a growth atlas, and interpenetration checks.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/progress.h"
#include "core/error.h"
#include "core/output_set.h"
#include "core/log.h"
#include "core/stopwatch.h"
#include "forensic/assets_directory.h"
#include "growth/atlas_targets.h"
#include "growth/automatic_weights.h"
#include "growth/growth_landmark_file.h"
#include "growth/growth_model.h"
#include "growth/growth_weights_file.h"
#include "growth/interpenetration.h"
#include "mesh/mesh_reader.h"
#include "mesh/mesh_writer.h"

namespace likeness::cli {
namespace {

struct GrowArgs {
    std::string mesh;
    std::string landmarks;
    std::string weights;
    double autoRadius = 0.0;  // > 0: automatic weights with this radius (mm)
    double fromAge = 0.0;
    double toAge = 0.0;
    std::string atlas;  // "riolo:male"
    std::string out;
    bool check = false;
    int preventSteps = 0;
    std::string interpolation;  // empty: the landmark file's
    std::string falloff = "wendland";
    std::string normalise = "overlap";
    double expansionShare = 0.0;
    bool linearPrecision = false;
    double scale = 1.0;
    bool flipFaces = false;
    std::string weightsOut;
    std::string landmarksOut;
};

const char* sourceName(growth::GrowthSource s) {
    switch (s) {
        case growth::GrowthSource::Atlas:
            return "atlas";
        case growth::GrowthSource::Keyframes:
            return "keyframes";
        case growth::GrowthSource::Similarity:
            return "similarity";
    }
    return "?";
}

void printInterpenetration(const char* what, const growth::InterpenetrationReport& r) {
    std::printf("%s: %zu crossing face pairs (%zu faces), %zu vertices crossed another part of the mesh\n", what,
                r.facePairs.size(), r.faces.size(), r.crossedVertices.size());
    std::string list;
    for (std::size_t i = 0; i < r.crossedVertices.size() && i < 10; ++i)
        list += (i ? ", " : "") + std::to_string(r.crossedVertices[i]);
    if (!list.empty())
        std::printf("  crossed vertices: %s%s\n", list.c_str(), r.crossedVertices.size() > 10 ? ", ..." : "");
}

int runGrow(const GrowArgs& a) {
    Stopwatch total;
    if (a.weights.empty() == !(a.autoRadius > 0.0)) throw Error("give either --weights W or --auto-weights RADIUS_MM");
    for (const auto& [flag, age] : {std::pair{"--from-age", a.fromAge}, std::pair{"--to-age", a.toAge}})
        if (!growth::plausibleAge(age))
            throw Error(std::string(flag) + " must be an age " + growth::ageRangeText() + " (got " +
                        std::to_string(age) + ")");
    OutputSet outputs({a.mesh, a.landmarks, a.weights});
    const std::string stagedMesh = outputs.stage(a.out);
    const std::string stagedWeights = a.weightsOut.empty() ? std::string() : outputs.stage(a.weightsOut);
    const std::string stagedLandmarks = a.landmarksOut.empty() ? std::string() : outputs.stage(a.landmarksOut);
    std::optional<growth::AtlasTargetOptions> atlasOptions;
    std::string atlasPath;
    if (!a.atlas.empty()) {
        const auto colon = a.atlas.find(':');
        if (colon == std::string::npos)
            throw Error("--atlas: expected ATLAS:SEX, e.g. riolo:male (got \"" + a.atlas + "\")");
        atlasOptions.emplace();
        atlasOptions->sex = growth::parseSex(a.atlas.substr(colon + 1), "--atlas " + a.atlas);
        atlasOptions->fromAge = a.fromAge;
        atlasOptions->toAge = a.toAge;
        atlasPath = forensic::assetsDirectory() + "/growth/" + a.atlas.substr(0, colon) + ".json";
        if (!std::filesystem::exists(atlasPath))
            throw Error("--atlas " + a.atlas + ": no atlas '" + a.atlas.substr(0, colon) + "' (" + atlasPath +
                        " not found)");
    }
    const int steps = 4 + (a.check || a.preventSteps > 0 ? 1 : 0);
    int step = 0;
    printProgress("grow", step, steps, "reading the landmarks and the mesh");
    // The small files first: their errors should not wait for a large mesh.
    growth::GrowthLandmarkSet set = growth::readGrowthLandmarks(a.landmarks);
    if (!a.interpolation.empty()) set.interpolation = growth::parseInterpolation(a.interpolation, "--interpolation");
    const std::optional<growth::GrowthAtlas> atlas =
        atlasPath.empty() ? std::nullopt : std::optional(growth::readGrowthAtlas(atlasPath));
    std::optional<growth::GrowthWeights> painted;
    if (!a.weights.empty()) painted = growth::readGrowthWeights(a.weights);
    mesh::ReadOptions readOptions;
    readOptions.scale = a.scale;
    mesh::TriangleMesh m = mesh::readMesh(a.mesh, readOptions);
    if (a.flipFaces)
        for (Vec3i& f : m.faces) std::swap(f[1], f[2]);
    if (m.signedVolume() < 0.0)
        logWarning(a.mesh +
                   ": its faces wind inwards (negative enclosed volume), so its normals point into the bone and "
                   "expansion grows inwards; pass --flip-faces if that is not meant");
    growth::checkLandmarksOnMesh(set, m, a.landmarks);

    printProgress("grow", ++step, steps, painted ? "checking the weights" : "computing automatic weights");
    Stopwatch weightsTime;
    growth::GrowthWeights weights;
    if (painted) {
        if (painted->vertexCount != m.vertexCount())
            throw Error(a.weights + ": weights for " + std::to_string(painted->vertexCount) + " vertices, " + a.mesh +
                        " has " + std::to_string(m.vertexCount()));
        weights = std::move(*painted);
        for (const growth::GrowthLandmark& l : set.landmarks)
            if (!weights.find(l.name))
                logWarning(a.weights + ": no layers for landmark '" + l.name + "'; it moves nothing");
    } else {
        growth::AutoWeightOptions o;
        o.radiusMm = a.autoRadius;
        o.falloff = growth::parseFalloff(a.falloff, "--falloff");
        o.normalisation = a.normalise == "none"         ? growth::Normalisation::None
                          : a.normalise == "everywhere" ? growth::Normalisation::Everywhere
                                                        : growth::Normalisation::WhereOverlapping;
        o.expansionShare = a.expansionShare;
        o.linearPrecision = a.linearPrecision;
        weights = growth::automaticWeights(m, set.landmarks, o);
    }
    const double weightsMs = weightsTime.elapsedMs();

    printProgress("grow", ++step, steps, "growth vectors");
    std::vector<Vec3> from;
    for (const growth::GrowthLandmark& l : set.landmarks)
        from.push_back(m.positions[static_cast<std::size_t>(l.vertex)]);
    std::vector<Vec3> deltas;
    std::vector<std::string> sources(set.landmarks.size(), "keyframes");
    std::optional<growth::AtlasGrowth> atlasGrowth;
    if (atlas) {
        atlasGrowth = growth::atlasGrowthVectors(*atlas, set.landmarks, from, *atlasOptions, set.interpolation);
        deltas = atlasGrowth->deltas;
        for (std::size_t i = 0; i < sources.size(); ++i) sources[i] = sourceName(atlasGrowth->sources[i]);
    } else {
        for (const growth::GrowthLandmark& l : set.landmarks) {
            if (l.keyframes.size() < 2)
                throw Error(a.landmarks + ": landmark '" + l.name + "' has one keyframe (age " +
                            std::to_string(l.keyframes[0].age) + "); growing needs two or more ages, or --atlas");
            if (!growth::coversAges(l, a.fromAge, a.toAge))
                logWarning(a.landmarks + ": landmark '" + l.name + "' has keyframes from " +
                           std::to_string(l.keyframes.front().age) + " to " + std::to_string(l.keyframes.back().age) +
                           " years; its growth is extrapolated");
            deltas.push_back(growth::growthVector(l, a.fromAge, a.toAge, set.interpolation));
        }
    }

    printProgress("grow", ++step, steps, "growing");
    Stopwatch growTime;
    growth::GrowResult grown = growth::growMesh(m, set.landmarks, deltas, weights);
    const double growMs = growTime.elapsedMs();
    std::optional<growth::InterpenetrationReport> check;
    std::optional<growth::PreventionResult> prevention;
    if (a.preventSteps > 0) {
        printProgress("grow", ++step, steps, "growing in sub-steps with collision checks");
        prevention = growth::preventInterpenetration(m, grown.mesh.positions,
                                                     {a.preventSteps, growth::SubstepOptions{}.maxRounds});
        grown.mesh = prevention->mesh;
    } else if (a.check) {
        printProgress("grow", ++step, steps, "checking for interpenetration");
        check = growth::checkInterpenetration(m, grown.mesh);
    }
    mesh::writeMesh(stagedMesh, grown.mesh);
    if (!a.weightsOut.empty())
        growth::writeGrowthWeights(stagedWeights, weights, std::filesystem::path(a.mesh).filename().string());
    if (!a.landmarksOut.empty()) {
        // The landmarks with their positions at both ages as grown, for adjusting and growing again: a
        // missing keyframe at the start age is the landmark's mesh vertex, at the target age that plus Δl.
        growth::GrowthLandmarkSet out = set;
        const auto keyAt = [](std::vector<growth::Keyframe>& keys, double age) {
            return std::find_if(keys.begin(), keys.end(),
                                [&](const growth::Keyframe& k) { return std::abs(k.age - age) < 1e-9; });
        };
        const auto insert = [](std::vector<growth::Keyframe>& keys, double age, const Vec3& p) {
            keys.insert(std::upper_bound(keys.begin(), keys.end(), age,
                                         [](double x, const growth::Keyframe& k) { return x < k.age; }),
                        growth::Keyframe{age, p});
        };
        for (std::size_t i = 0; i < out.landmarks.size(); ++i) {
            auto& keys = out.landmarks[i].keyframes;
            auto start = keyAt(keys, a.fromAge);
            const Vec3 base = start != keys.end() ? start->position : from[i];
            if (start == keys.end()) insert(keys, a.fromAge, base);
            if (keyAt(keys, a.toAge) == keys.end()) insert(keys, a.toAge, base + deltas[i]);
        }
        growth::writeGrowthLandmarks(stagedLandmarks, out);
    }
    outputs.commit();
    printProgress("grow", steps, steps, "done");

    std::printf("mesh: %s, %zu vertices, %zu triangles\n", a.mesh.c_str(), m.vertexCount(), m.faceCount());
    std::printf("growing from %.3g to %.3g years (%s), %zu landmarks, %s interpolation\n", a.fromAge, a.toAge,
                a.toAge >= a.fromAge ? "forwards" : "backwards", set.landmarks.size(),
                growth::interpolationName(set.interpolation).c_str());
    char automatic[128];
    std::snprintf(automatic, sizeof automatic, "automatic, radius %.4g mm, %s falloff, %s", a.autoRadius,
                  a.falloff.c_str(),
                  a.linearPrecision ? "moving least squares" : ("normalised " + a.normalise).c_str());
    std::printf("weights: %s (%.1f ms)\n", a.weights.empty() ? automatic : a.weights.c_str(), weightsMs);
    if (atlasGrowth) {
        const growth::AtlasTargets& t = atlasGrowth->targets;
        std::printf("atlas: %s %s, %zu distances met by the landmarks; %s, largest residual %.2g mm\n  %s\n",
                    atlas->id.c_str(), growth::sexName(atlasOptions->sex).c_str(), t.pairs.size(),
                    t.converged ? "all met" : "NOT all met (a least-squares compromise)", t.maxResidualMm,
                    atlas->citation.c_str());
        for (const growth::AtlasPair& p : t.pairs)
            std::printf("  %-8s %-22s %-22s ratio %.4f: %.2f -> %.2f mm\n", p.measure.c_str(),
                        set.landmarks[static_cast<std::size_t>(p.a)].name.c_str(),
                        set.landmarks[static_cast<std::size_t>(p.b)].name.c_str(), p.ratio, p.measuredMm, p.achievedMm);
    }
    std::printf("%-24s %-10s %10s %10s\n", "landmark", "from", "|dl| mm", "g_e mm");
    for (std::size_t i = 0; i < set.landmarks.size(); ++i) {
        const growth::LandmarkWeights* layer = weights.find(set.landmarks[i].name);
        const double ge =
            growth::landmarkGrowth(deltas[i], grown.normals[static_cast<std::size_t>(set.landmarks[i].vertex)])
                .expansion;
        std::printf("%-24s %-10s %10.3f %+10.3f%s\n", set.landmarks[i].name.c_str(), sources[i].c_str(),
                    deltas[i].norm(), ge, layer ? "" : "  (no weights)");
    }
    double mean = 0.0, largest = 0.0;
    std::size_t moved = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const double d = (grown.mesh.positions[v] - m.positions[v]).norm();
        mean += d;
        largest = std::max(largest, d);
        moved += d > 0.0;
    }
    std::printf("displacement: mean %.3f mm, max %.3f mm, %zu of %zu vertices moved (grow %.1f ms)\n",
                mean / static_cast<double>(std::max<std::size_t>(1, m.vertexCount())), largest, moved, m.vertexCount(),
                growMs);
    if (check) printInterpenetration("interpenetration", *check);
    if (prevention) {
        std::printf(
            "prevention: %d sub-steps, %zu vertices frozen where they collided, %.1f %% of the displacement kept\n",
            a.preventSteps, prevention->frozenVertices.size(), 100.0 * prevention->keptFraction);
        printInterpenetration("interpenetration left", prevention->remaining);
    }
    if (!a.weightsOut.empty()) std::printf("wrote %s\n", a.weightsOut.c_str());
    if (!a.landmarksOut.empty()) std::printf("wrote %s\n", a.landmarksOut.c_str());
    std::printf("wrote %s (total %.2f s)\n", a.out.c_str(), total.elapsedMs() / 1000.0);
    return 0;
}

}  // namespace

void addGrowCommand(CLI::App& app, Runner& run) {
    auto a = std::make_shared<GrowArgs>();
    CLI::App* cmd = app.add_subcommand("grow", "Grow a skull forwards or backwards in time (seed 002, equations 1-3)");
    cmd->add_option("--mesh", a->mesh,
                    "Skull mesh at --from-age (.obj .stl .ply .off .gltf .glb), faces wound outwards")
        ->required();
    cmd->add_option("--landmarks", a->landmarks,
                    "Growth landmarks with their positions by age (likeness-growth-landmarks/1)")
        ->required();
    auto* weights = cmd->add_option("--weights", a->weights, "Painted weights (likeness-growth-weights/1)");
    auto* autoWeights =
        cmd->add_option("--auto-weights", a->autoRadius,
                        "Automatic weights: geodesic falloff of this radius, mm (a landmark's radius_mm wins)")
            ->check(CLI::PositiveNumber);
    weights->excludes(autoWeights);
    cmd->add_option("--from-age", a->fromAge, "Age of the mesh, years")->required();
    cmd->add_option("--to-age", a->toAge, "Target age, years (below --from-age grows backwards)")->required();
    cmd->add_option("--atlas", a->atlas,
                    "Target positions from a growth atlas, ATLAS:SEX (riolo:male, riolo:female; ages 6-16)");
    cmd->add_option("--out", a->out, "Grown mesh (.ply .obj .stl .off .gltf .glb)")->required();
    cmd->add_flag("--check-interpenetration", a->check, "Report faces that cross and vertices that crossed the mesh");
    cmd->add_option("--prevent-interpenetration", a->preventSteps,
                    "Grow in this many sub-steps, freezing vertices where they would collide")
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--interpolation", a->interpolation, "Between keyframes: linear or smooth (default: the file's)")
        ->check(CLI::IsMember({"linear", "smooth"}));
    cmd->add_option("--falloff", a->falloff, "Automatic weights: wendland (default), smooth, linear, gaussian, inverse")
        ->check(CLI::IsMember({"wendland", "smooth", "linear", "gaussian", "inverse"}));
    cmd->add_option("--normalise", a->normalise,
                    "Automatic weights: overlap (sum 1 where regions overlap, default), everywhere, none")
        ->check(CLI::IsMember({"overlap", "everywhere", "none"}));
    cmd->add_flag("--linear-precision", a->linearPrecision,
                  "Automatic weights by moving least squares: they reproduce uniform (affine) growth exactly; "
                  "best for a whole skull grown from many landmarks");
    cmd->add_option("--expansion-share", a->expansionShare,
                    "Automatic weights: the share of each weight in the expansion layer, the rest in shift (default 0)")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--scale", a->scale, "Mesh units -> mm (default 1)")->check(CLI::PositiveNumber);
    cmd->add_flag("--flip-faces", a->flipFaces, "Reverse the winding of a mesh whose normals point inwards");
    cmd->add_option("--weights-out", a->weightsOut, "Save the weights used (e.g. the automatic ones) for painting");
    cmd->add_option("--landmarks-out", a->landmarksOut, "Save the landmarks with their positions at both ages");
    cmd->callback([a, &run] { run = [a] { return runGrow(*a); }; });
}

}  // namespace likeness::cli

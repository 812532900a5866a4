// Two-way surface distances over the face region; see evaluation.h for the definitions.
#include "evaluation/evaluation.h"

#include <optional>

#include "core/error.h"
#include "raycast/ray_scene.h"

namespace likeness::evaluation {
namespace {

// Sub-region of every sample (-1 outside the region or without a group), and whether it is in the region.
struct Labels {
    std::vector<bool> inRegion;
    std::vector<int> subRegion;
};

Labels label(const SurfaceSamples& s, const FaceRegion* region) {
    Labels l;
    l.inRegion.assign(s.points.size(), region == nullptr);
    l.subRegion.assign(s.points.size(), -1);
    if (!region) return l;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        l.inRegion[i] = region->contains(s.points[i]);
        if (const auto sub = region->subRegion(s.points[i])) l.subRegion[i] = static_cast<int>(*sub);
    }
    return l;
}

DistanceStatistics statisticsWhere(const std::vector<double>& d, const SurfaceSamples& s,
                                   const std::vector<int>& subRegion, int wanted) {
    std::vector<double> values, weights;
    for (std::size_t i = 0; i < d.size(); ++i)
        if (subRegion[i] == wanted) {
            values.push_back(d[i]);
            weights.push_back(s.areas[i]);
        }
    return distanceStatistics(values, weights);
}

Json statisticsToJson(const DistanceStatistics& s) {
    return Json{{"samples", s.samples},
                {"area_mm2", s.area},
                {"mean_abs_mm", s.meanAbsolute},
                {"rms_mm", s.rms},
                {"median_mm", s.median},
                {"p95_mm", s.p95},
                {"max_mm", s.max},
                {"within_2_5mm", s.within2_5mm},
                {"within_5mm", s.within5mm},
                {"signed_mean_mm", s.signedMean}};
}

}  // namespace

Evaluation evaluateReconstruction(const mesh::TriangleMesh& reconstruction, const mesh::TriangleMesh& truth,
                                  const FaceRegion* region, const EvaluationOptions& options) {
    if (truth.faces.empty()) throw Error(options.truthName + ": the mesh has no triangles");
    if (reconstruction.faces.empty()) throw Error(options.reconstructionName + ": the mesh has no triangles");
    Evaluation e;
    e.faceRegion = region != nullptr;
    mesh::TriangleMesh outerTruth, outerRecon;
    if (options.outerSurfacesOnly) {
        OuterSurfaceReport truthReport, reconReport;
        outerTruth = outerSurface(truth, options.outer, &truthReport);
        outerRecon = outerSurface(reconstruction, options.outer, &reconReport);
        e.truthOuter = truthReport;
        e.reconstructionOuter = reconReport;
        if (outerTruth.faces.empty())
            throw Error(options.truthName + ": no triangle of the mesh can be seen from outside");
    }
    if (options.outerSurfacesOnly && outerRecon.faces.empty())
        throw Error(options.reconstructionName + ": no triangle of the mesh can be seen from outside");
    const mesh::TriangleMesh& truthSkin = options.outerSurfacesOnly ? outerTruth : truth;
    const mesh::TriangleMesh& reconSkin = options.outerSurfacesOnly ? outerRecon : reconstruction;
    const SurfaceSamples allTruth = sampleSurface(truthSkin, options.sampling);
    const SurfaceSamples allRecon = sampleSurface(reconSkin, options.sampling);
    const Labels truthLabels = label(allTruth, region);
    const Labels reconLabels = label(allRecon, region);
    const SurfaceSamples truthSamples = selectSamples(allTruth, truthLabels.inRegion);
    const SurfaceSamples reconSamples = selectSamples(allRecon, reconLabels.inRegion);
    const char* where = region ? " lies in the face region" : " has area";
    if (truthSamples.points.empty()) throw Error(options.truthName + ": no part of the surface" + where);
    if (reconSamples.points.empty()) throw Error(options.reconstructionName + ": no part of the surface" + where);

    const raycast::RayScene truthScene(truthSkin);
    const raycast::RayScene reconScene(reconSkin);
    const std::vector<double> toRecon = signedDistances(truthSamples, reconScene, SignFrom::SampleNormal);
    const std::vector<double> toTruth = signedDistances(reconSamples, truthScene, SignFrom::TargetNormal);

    std::vector<int> truthSub, reconSub;
    for (std::size_t i = 0; i < truthLabels.inRegion.size(); ++i)
        if (truthLabels.inRegion[i]) truthSub.push_back(truthLabels.subRegion[i]);
    for (std::size_t i = 0; i < reconLabels.inRegion.size(); ++i)
        if (reconLabels.inRegion[i]) reconSub.push_back(reconLabels.subRegion[i]);

    const auto row = [&](std::string name, DistanceStatistics a, DistanceStatistics b) {
        RegionEvaluation r{std::move(name), a, b, 0.5 * (a.meanAbsolute + b.meanAbsolute)};
        e.regions.push_back(std::move(r));
    };
    row(region ? "face" : "all", distanceStatistics(toRecon, truthSamples.areas),
        distanceStatistics(toTruth, reconSamples.areas));
    if (region)
        for (FaceSubRegion sub : region->subRegions()) {
            const int k = static_cast<int>(sub);
            const DistanceStatistics a = statisticsWhere(toRecon, truthSamples, truthSub, k);
            const DistanceStatistics b = statisticsWhere(toTruth, reconSamples, reconSub, k);
            if (a.samples > 0 && b.samples > 0) row(std::string(faceSubRegionName(sub)), a, b);
        }
    return e;
}

Json evaluationToJson(const Evaluation& evaluation) {
    Json regions = Json::array();
    for (const RegionEvaluation& r : evaluation.regions)
        regions.push_back(Json{{"name", r.name},
                               {"symmetric_mean_mm", r.symmetricMean},
                               {"truth_to_reconstruction", statisticsToJson(r.truthToReconstruction)},
                               {"reconstruction_to_truth", statisticsToJson(r.reconstructionToTruth)}});
    Json out{{"region", evaluation.faceRegion ? "face" : "all"}, {"regions", regions}};
    const auto outerJson = [](const OuterSurfaceReport& o) {
        return Json{
            {"faces", o.faces}, {"outer_faces", o.outerFaces}, {"area_mm2", o.area}, {"outer_area_mm2", o.outerArea}};
    };
    if (evaluation.truthOuter) out["truth_outer_surface"] = outerJson(*evaluation.truthOuter);
    if (evaluation.reconstructionOuter)
        out["reconstruction_outer_surface"] = outerJson(*evaluation.reconstructionOuter);
    return out;
}

}  // namespace likeness::evaluation

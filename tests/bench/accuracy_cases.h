#pragma once
// The two accuracy cases of the benchmarks, read in place from ../shared/data: mean-skull-skin (a skull and
// its registered skin, mm) and cthead (skull and skin segmented at 1300 / 600), each with Rhine's 32 dowels
// placed automatically (cthead first turned into the anatomical frame) and two depth sources: "oracle"
// (measured on the true skin along each dowel: the first hit of the ray from its base) and Rhine's American
// Caucasian male normal table.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "evaluation/face_region.h"
#include "forensic/depth_lookup.h"
#include "forensic/dowel_placement.h"
#include "forensic/landmark_catalogue.h"
#include "forensic/rhine_placement.h"
#include "forensic/skull_model.h"
#include "forensic/tissue_depth_library.h"
#include "mesh/mesh_reader.h"
#include "raycast/ray_scene.h"
#include "volume/read_volume.h"
#include "volume/tissue_surface.h"

namespace likeness::bench {

struct AccuracyCase {
    std::string name;
    mesh::TriangleMesh skull, skin;
    forensic::RhinePlacementOptions placement;
    // Filled by prepareCase:
    std::unique_ptr<forensic::SkullModel> model;
    std::unique_ptr<raycast::RayScene> skinScene;
    forensic::DowelSet dowels;
    std::unique_ptr<evaluation::FaceRegion> region;
    std::vector<std::pair<std::string, std::vector<double>>> depthSources;  // "oracle", "rhine male normal"
};

inline std::vector<double> oracleDepths(const raycast::RayScene& skin, const forensic::DowelSet& dowels) {
    std::vector<double> depths;
    for (const forensic::Dowel& d : dowels.dowels) {
        raycast::Ray ray;
        ray.origin = d.position;
        ray.direction = d.direction;
        const raycast::Hit h = skin.intersect(ray);
        depths.push_back(h.hit ? h.distance : 0.0);
    }
    return depths;
}

// Places the dowels, the face region and the depth sources.
inline void prepareCase(AccuracyCase& c, const forensic::TissueDepthLibrary& library,
                        const forensic::LandmarkCatalogue& catalogue) {
    c.model = std::make_unique<forensic::SkullModel>(c.skull);
    c.dowels = forensic::placeRhineDowels(*c.model, c.placement);
    forensic::placeDowels(*c.model, c.dowels);
    c.skinScene = std::make_unique<raycast::RayScene>(c.skin);
    std::vector<evaluation::FaceLandmark> landmarks;
    std::vector<std::string> names;
    for (const forensic::Dowel& d : c.dowels.dowels) {
        landmarks.push_back({d.name, d.position});
        names.push_back(d.name);
    }
    c.region = std::make_unique<evaluation::FaceRegion>(landmarks);
    forensic::DepthLookupOptions lookupOptions;
    lookupOptions.catalogue = &catalogue;
    const forensic::DepthLookup rhine =
        forensic::lookupDepths(library, "rhine:american-caucasian:male:normal", names, lookupOptions);
    std::vector<double> rhineDepths;
    for (const forensic::LandmarkDepth& ld : rhine.depths) rhineDepths.push_back(ld.depthMm);
    c.depthSources = {{"oracle", oracleDepths(*c.skinScene, c.dowels)}, {"rhine male normal", rhineDepths}};
}

inline std::vector<AccuracyCase> loadAccuracyCases(const std::string& data) {
    std::vector<AccuracyCase> cases(2);
    cases[0].name = "mean-skull-skin";
    cases[0].skull = mesh::readMesh(data + "/mean-skull-skin/skull.obj");
    cases[0].skin = mesh::readMesh(data + "/mean-skull-skin/skin.obj");
    cases[1].name = "cthead";
    const volume::Volume ct = volume::readVolume(data + "/cthead/CThead.nhdr");
    cases[1].skull = volume::extractBoneSurface(ct, {1300.0}).mesh;
    cases[1].skin = volume::extractSkinSurface(ct, {600.0}).mesh;
    // cthead's grid: slice 1 is the vertex (superior = -z), row 0 the face (anterior = -y); taken as a proper
    // (unmirrored) scan, the subject's left is then -x.
    cases[1].placement.rotation = (Mat3() << -1, 0, 0, 0, 0, -1, 0, -1, 0).finished();
    return cases;
}

}  // namespace likeness::bench

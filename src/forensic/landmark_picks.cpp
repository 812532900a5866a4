#include "forensic/landmark_picks.h"

#include <map>
#include <memory>

#include "core/error.h"
#include "core/json_file.h"
#include "forensic/dowel_placement.h"

namespace likeness::forensic {

namespace {
constexpr const char* kFormat = "likeness-landmark-picks/1";
}

LandmarkPicks readLandmarkPicks(const std::string& path) {
    const Json doc = readJsonFile(path);
    requireFormat(doc, kFormat, path);
    LandmarkPicks out;
    out.landmarkSet = doc.value("landmark_set", "");
    out.how = doc.value("how", "");
    const Json& frame = requireField(doc, "frame", path);
    const Json& rotation = requireField(frame, "rotation", path + ": frame");
    if (!rotation.is_array() || rotation.size() != 9) throw Error(path + ": frame.rotation must hold 9 numbers");
    for (int k = 0; k < 9; ++k) out.frame.rotation(k / 3, k % 3) = rotation[k].get<double>();
    if (!(out.frame.rotation * out.frame.rotation.transpose()).isApprox(Mat3::Identity(), 1e-6) ||
        out.frame.rotation.determinant() < 0)
        throw Error(path + ": frame.rotation is not a rotation");
    out.frame.translation = vec3FromJson(requireField(frame, "translation", path + ": frame"), path + ": frame.translation");
    for (const Json& p : requireField(doc, "picks", path)) {
        LandmarkPick pick;
        pick.name = requireField(p, "name", path + ": pick").get<std::string>();
        const std::string context = path + ": pick " + pick.name;
        try {
            pick.view = parseProjectionView(requireField(p, "view", context).get<std::string>());
        } catch (const Error& e) {
            throw Error(context + ": " + e.what());
        }
        pick.uv = {requireField(p, "u", context).get<double>(), requireField(p, "v", context).get<double>()};
        out.picks.push_back(pick);
    }
    return out;
}

void writeLandmarkPicks(const std::string& path, const LandmarkPicks& picks) {
    Json doc;
    doc["format"] = kFormat;
    doc["landmark_set"] = picks.landmarkSet;
    doc["how"] = picks.how;
    Json rotation = Json::array();
    for (int k = 0; k < 9; ++k) rotation.push_back(picks.frame.rotation(k / 3, k % 3));
    doc["frame"] = {{"rotation", rotation}, {"translation", vec3ToJson(picks.frame.translation)}};
    Json list = Json::array();
    for (const LandmarkPick& p : picks.picks)
        list.push_back({{"name", p.name}, {"view", projectionViewName(p.view)}, {"u", p.uv.x()}, {"v", p.uv.y()}});
    doc["picks"] = list;
    writeJsonFile(path, doc);
}

DowelSet backProjectPicks(const SkullModel& skull, const LandmarkPicks& picks, const std::string& context,
                          double normalRadiusMm) {
    std::map<ProjectionView, std::unique_ptr<SkullProjection>> views;
    SkullProjectionOptions po;
    po.pixelMm = 4.0;  // only the geometry of the view is used; back-projection casts exact rays
    DowelSet set;
    set.landmarkSet = picks.landmarkSet;
    for (const LandmarkPick& p : picks.picks) {
        auto& v = views[p.view];
        if (!v) v = std::make_unique<SkullProjection>(skull, picks.frame, p.view, po);
        const auto hit = v->backProject(p.uv);
        if (!hit)
            throw Error(context + ": pick " + p.name + " (" + projectionViewName(p.view) + " view, u " +
                        std::to_string(p.uv.x()) + ", v " + std::to_string(p.uv.y()) + ") misses the skull");
        Dowel d;
        d.name = p.name;
        d.position = *hit;
        set.dowels.push_back(d);
    }
    PlacementOptions options;
    options.normalRadiusMm = normalRadiusMm;
    options.context = context;
    placeDowels(skull, set, options);
    return set;
}

}  // namespace likeness::forensic

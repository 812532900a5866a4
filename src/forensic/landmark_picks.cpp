#include "forensic/landmark_picks.h"

#include <cmath>
#include <map>
#include <set>
#include <memory>

#include "core/error.h"
#include "core/json_file.h"
#include "forensic/dowel_placement.h"

namespace likeness::forensic {

namespace {
constexpr const char* kFormat = "likeness-landmark-picks/1";

std::string text(const Json& doc, const std::string& key, const std::string& where, bool required) {
    if (!doc.contains(key)) {
        if (required) throw Error(where + ": missing field '" + key + "'");
        return {};
    }
    if (!doc[key].is_string()) throw Error(where + ": '" + key + "' must be a string");
    return doc[key].get<std::string>();
}
}  // namespace

LandmarkPicks readLandmarkPicks(const std::string& path) {
    const Json doc = readJsonFile(path);
    requireFormat(doc, kFormat, path);
    LandmarkPicks out;
    out.landmarkSet = text(doc, "landmark_set", path, false);
    out.how = text(doc, "how", path, false);
    const Json& frame = requireField(doc, "frame", path);
    const Json& rotation = requireField(frame, "rotation", path + ": frame");
    if (!rotation.is_array() || rotation.size() != 9) throw Error(path + ": frame.rotation must hold 9 numbers");
    for (int k = 0; k < 9; ++k) out.frame.rotation(k / 3, k % 3) = finiteNumber(rotation[k], path + ": frame.rotation");
    if (!(out.frame.rotation * out.frame.rotation.transpose()).isApprox(Mat3::Identity(), 1e-6) ||
        out.frame.rotation.determinant() < 0)
        throw Error(path + ": frame.rotation is not a rotation");
    out.frame.translation = vec3FromJson(requireField(frame, "translation", path + ": frame"), path + ": frame.translation");
    const Json& picks = requireField(doc, "picks", path);
    if (!picks.is_array()) throw Error(path + ": picks must be an array");
    std::set<std::string> names;
    for (std::size_t i = 0; i < picks.size(); ++i) {
        const Json& p = picks[i];
        const std::string at = path + ": picks[" + std::to_string(i) + "]";
        if (!p.is_object()) throw Error(at + ": expected an object");
        LandmarkPick pick;
        pick.name = text(p, "name", at, true);
        const std::string context = path + ": pick " + pick.name;
        if (!names.insert(pick.name).second) throw Error(context + ": given twice");
        try {
            pick.view = parseProjectionView(text(p, "view", context, true));
        } catch (const Error& e) {
            throw Error(context + ": " + e.what());
        }
        pick.uv = {finiteNumber(requireField(p, "u", context), context + ": u"),
                   finiteNumber(requireField(p, "v", context), context + ": v")};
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

#include "forensic/dowel_file.h"

#include <cmath>
#include <set>

#include "core/error.h"
#include "core/json_file.h"

namespace likeness::forensic {

const Dowel* DowelSet::find(const std::string& name) const {
    for (const Dowel& d : dowels)
        if (d.name == name) return &d;
    return nullptr;
}

namespace {

constexpr const char* kFormat = "likeness-dowels/1";

Vec3 finiteVec3(const Json& value, const std::string& context) {
    const Vec3 v = vec3FromJson(value, context);
    if (!v.allFinite()) throw Error(context + ": not finite");
    return v;
}

}  // namespace

Dowel dowelFromJson(const Json& e, const std::string& context) {
    std::string where = context;
    if (!e.is_object()) throw Error(where + ": expected an object");
    Dowel d;
    if (e.contains("name")) {
        if (!e["name"].is_string()) throw Error(where + ": 'name' must be a string");
        d.name = e["name"].get<std::string>();
        if (!d.name.empty()) where += " ('" + d.name + "')";
    }
    d.position = finiteVec3(requireField(e, "position", where), where + " position");
    if (d.position.cwiseAbs().maxCoeff() > kMaxCoordinateMm)
        throw Error(where + ": position is " + std::to_string(d.position.cwiseAbs().maxCoeff()) +
                    " mm from the origin, past the " + std::to_string(int(kMaxCoordinateMm)) + " mm a skull can lie");
    if (e.contains("direction") && !e["direction"].is_null()) {
        const Vec3 dir = finiteVec3(e["direction"], where + " direction");
        // Scaled to its largest component first: the length of [1e308, 1e308, 0] overflows.
        const double largest = dir.cwiseAbs().maxCoeff();
        if (!(largest > 0.0) || (dir / largest).norm() * largest < 1e-9)
            throw Error(where + ": direction has zero length");
        // A direction that is unit already is kept bit for bit, so files written from dowels read back equal.
        const Vec3 scaled = dir / largest;
        d.direction = std::abs(dir.norm() - 1.0) > 1e-12 ? Vec3(scaled.normalized()) : dir;
        d.hasDirection = true;
    }
    if (e.contains("depth_mm") && !e["depth_mm"].is_null()) {
        const double depth = finiteNumber(e["depth_mm"], where + " depth_mm");
        if (depth < 0) throw Error(where + ": depth_mm is negative");
        if (depth > kMaxDepthMm)
            throw Error(where + ": depth_mm " + std::to_string(depth) + " is past the " +
                        std::to_string(int(kMaxDepthMm)) + " mm any soft tissue reaches");
        d.depthMm = depth;
    }
    if (e.contains("uv") && !e["uv"].is_null()) {
        const Json& uv = e["uv"];
        if (!uv.is_array() || uv.size() != 2) throw Error(where + ": 'uv' must be [u, v]");
        d.uv = Vec2(finiteNumber(uv[0], where + " uv"), finiteNumber(uv[1], where + " uv"));
    }
    if (e.contains("set")) {
        if (!e["set"].is_string() || e["set"].get<std::string>().empty())
            throw Error(where + ": 'set' must be a non-empty string");
        d.set = e["set"].get<std::string>();
    }
    return d;
}

Json dowelToJson(const Dowel& d) {
    Json e = Json::object();
    if (!d.name.empty()) e["name"] = d.name;
    e["position"] = vec3ToJson(d.position);
    if (d.hasDirection) e["direction"] = vec3ToJson(d.direction);
    if (d.depthMm) e["depth_mm"] = *d.depthMm;
    if (d.uv) e["uv"] = {d.uv->x(), d.uv->y()};
    if (d.set != "standard") e["set"] = d.set;
    return e;
}

DowelSet readDowelFile(const std::string& path) {
    const Json doc = readJsonFile(path);
    if (!doc.is_object()) throw Error(path + ": expected a JSON object");
    requireFormat(doc, kFormat, path);
    if (doc.contains("units") && doc["units"] != "mm")
        throw Error(path + ": units must be \"mm\" (got " + doc["units"].dump() + ")");
    DowelSet set;
    if (doc.contains("landmark_set")) {
        if (!doc["landmark_set"].is_string()) throw Error(path + ": 'landmark_set' must be a string");
        set.landmarkSet = doc["landmark_set"].get<std::string>();
    }
    const Json& list = requireField(doc, "dowels", path);
    if (!list.is_array() || list.empty()) throw Error(path + ": 'dowels' must be a non-empty array");
    if (list.size() > kMaxDowels)
        throw Error(path + ": " + std::to_string(list.size()) + " dowels, more than the " +
                    std::to_string(kMaxDowels) + " a case may have");
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string where = path + ": dowel " + std::to_string(i);
        Dowel d = dowelFromJson(list[i], where);
        if (!d.name.empty() && !names.insert(d.name).second) throw Error(where + " ('" + d.name + "'): duplicate name");
        set.dowels.push_back(std::move(d));
    }
    return set;
}

void writeDowelFile(const std::string& path, const DowelSet& set) {
    Json list = Json::array();
    for (const Dowel& d : set.dowels) list.push_back(dowelToJson(d));
    Json doc{{"format", kFormat}, {"units", "mm"}};
    if (!set.landmarkSet.empty()) doc["landmark_set"] = set.landmarkSet;
    doc["dowels"] = std::move(list);
    writeJsonFile(path, doc);
}

}  // namespace likeness::forensic

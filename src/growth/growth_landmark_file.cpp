#include "growth/growth_landmark_file.h"

#include <cmath>
#include <cstdint>
#include <set>

#include "core/error.h"
#include "core/json_file.h"

namespace likeness::growth {
namespace {

constexpr const char* kFormat = "likeness-growth-landmarks/1";

}  // namespace

const GrowthLandmark* GrowthLandmarkSet::find(const std::string& name) const {
    for (const GrowthLandmark& l : landmarks)
        if (l.name == name) return &l;
    return nullptr;
}

GrowthLandmarkSet readGrowthLandmarks(const std::string& path, EmptyLandmarks empty) {
    const Json doc = readJsonFile(path);
    requireFormat(doc, kFormat, path);
    if (doc.contains("units") && doc["units"] != "mm")
        throw Error(path + ": 'units' must be \"mm\" (got " + doc["units"].dump() + ")");
    if (doc.contains("age_units") && doc["age_units"] != "years")
        throw Error(path + ": 'age_units' must be \"years\" (got " + doc["age_units"].dump() + ")");
    GrowthLandmarkSet set;
    if (doc.contains("mesh")) {
        if (!doc["mesh"].is_string()) throw Error(path + ": 'mesh' must be a string");
        set.mesh = doc["mesh"].get<std::string>();
    }
    if (doc.contains("interpolation")) {
        if (!doc["interpolation"].is_string()) throw Error(path + ": 'interpolation' must be a string");
        set.interpolation = parseInterpolation(doc["interpolation"].get<std::string>(), path);
    }
    const Json& list = requireField(doc, "landmarks", path);
    if (!list.is_array() || (list.empty() && empty == EmptyLandmarks::Refused))
        throw Error(path + ": 'landmarks' must be a non-empty array");
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Json& e = list[i];
        std::string where = path + ": landmark " + std::to_string(i);
        if (!e.is_object()) throw Error(where + ": expected an object");
        GrowthLandmark l;
        const Json& name = requireField(e, "name", where);
        if (!name.is_string() || name.get<std::string>().empty())
            throw Error(where + ": 'name' must be a non-empty string");
        l.name = name.get<std::string>();
        where += " ('" + l.name + "')";
        if (!names.insert(l.name).second) throw Error(where + ": duplicate name");
        const Json& vertex = requireField(e, "vertex", where);
        if (!vertex.is_number_integer() || vertex.get<long long>() < 0 || vertex.get<long long>() > INT32_MAX)
            throw Error(where + ": 'vertex' must be a vertex index (a whole number >= 0)");
        l.vertex = static_cast<int>(vertex.get<long long>());
        if (e.contains("radius_mm") && !e["radius_mm"].is_null()) {
            const Json& r = e["radius_mm"];
            if (!r.is_number() || !(r.get<double>() > 0.0) || !std::isfinite(r.get<double>()))
                throw Error(where + ": 'radius_mm' must be a positive number");
            l.radiusMm = r.get<double>();
        }
        const Json& keys = requireField(e, "keyframes", where);
        if (!keys.is_array() || keys.empty()) throw Error(where + ": 'keyframes' must be a non-empty array");
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const std::string at = where + " keyframe " + std::to_string(k);
            if (!keys[k].is_object()) throw Error(at + ": expected an object {\"age\", \"position\"}");
            const Json& age = requireField(keys[k], "age", at);
            if (!age.is_number() || !plausibleAge(age.get<double>()))
                throw Error(at + ": 'age' must be a number of years " + ageRangeText());
            Keyframe key;
            key.age = age.get<double>();
            key.position = vec3FromJson(requireField(keys[k], "position", at), at + " position");
            if (!key.position.allFinite()) throw Error(at + " position: not finite");
            if (!l.keyframes.empty() && !(key.age > l.keyframes.back().age))
                throw Error(at + ": ages must be strictly ascending (" + std::to_string(key.age) + " after " +
                            std::to_string(l.keyframes.back().age) + ")");
            l.keyframes.push_back(key);
        }
        set.landmarks.push_back(std::move(l));
    }
    return set;
}

void writeGrowthLandmarks(const std::string& path, const GrowthLandmarkSet& set) {
    Json list = Json::array();
    for (const GrowthLandmark& l : set.landmarks) {
        Json keys = Json::array();
        for (const Keyframe& k : l.keyframes) keys.push_back({{"age", k.age}, {"position", vec3ToJson(k.position)}});
        Json e{{"name", l.name}, {"vertex", l.vertex}};
        if (l.radiusMm) e["radius_mm"] = *l.radiusMm;
        e["keyframes"] = std::move(keys);
        list.push_back(std::move(e));
    }
    Json doc{{"format", kFormat}, {"units", "mm"}, {"age_units", "years"}};
    if (!set.mesh.empty()) doc["mesh"] = set.mesh;
    doc["interpolation"] = interpolationName(set.interpolation);
    doc["landmarks"] = std::move(list);
    writeJsonFile(path, doc);
}

void checkLandmarksOnMesh(const GrowthLandmarkSet& set, const mesh::TriangleMesh& mesh, const std::string& context) {
    for (const GrowthLandmark& l : set.landmarks)
        if (l.vertex < 0 || static_cast<std::size_t>(l.vertex) >= mesh.vertexCount())
            throw Error(context + ": landmark '" + l.name + "': vertex " + std::to_string(l.vertex) +
                        " is outside the mesh (" + std::to_string(mesh.vertexCount()) + " vertices)");
}

}  // namespace likeness::growth

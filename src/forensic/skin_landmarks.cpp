#include "forensic/skin_landmarks.h"

#include <algorithm>
#include <map>

#include "core/error.h"

namespace likeness::forensic {

const std::vector<std::string>& skinLandmarkCatalogue() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n = {"supraglabella",   "glabella",         "nasion",           "end-of-nasals",
                                      "mid-philtrum",    "upper-lip-margin", "lower-lip-margin", "chin-lip-fold",
                                      "mental-eminence", "beneath-chin"};
        for (const char* b : {"frontal-eminence", "supraorbital", "suborbital", "inferior-malar", "lateral-orbit",
                              "zygomatic-arch", "supraglenoid", "gonion", "supra-m2", "occlusal-line", "sub-m2"}) {
            n.push_back(std::string(b) + "-l");
            n.push_back(std::string(b) + "-r");
        }
        return n;
    }();
    return names;
}

Json headTransformToJson(const HeadTransform& t) {
    Json rows = Json::array();
    for (int r = 0; r < 3; ++r) rows.push_back({t.rotation(r, 0), t.rotation(r, 1), t.rotation(r, 2)});
    return {{"scale", t.scale}, {"rotation", std::move(rows)}, {"translation", vec3ToJson(t.translation)}};
}

HeadTransform headTransformFromJson(const Json& value, const std::string& context) {
    HeadTransform t;
    const Json& s = requireField(value, "scale", context);
    if (!s.is_number() || !(s.get<double>() > 0.0)) throw Error(context + ": scale must be a positive number");
    t.scale = s.get<double>();
    const Json& rows = requireField(value, "rotation", context);
    if (!rows.is_array() || rows.size() != 3) throw Error(context + ": rotation must be three rows [[..],[..],[..]]");
    for (int r = 0; r < 3; ++r)
        t.rotation.row(r) = vec3FromJson(rows[r], context + ": rotation[" + std::to_string(r) + "]").transpose();
    if ((t.rotation * t.rotation.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        std::abs(t.rotation.determinant() - 1.0) > 1e-6)
        throw Error(context + ": rotation must be orthonormal with determinant +1 (no mirroring)");
    t.translation = vec3FromJson(requireField(value, "translation", context), context + ": translation");
    return t;
}

SkinLandmarks skinLandmarksFromJson(const Json& doc, const std::string& context) {
    requireFormat(doc, kSkinLandmarksFormat, context);
    SkinLandmarks out;
    try {
        if (doc.contains("mesh")) out.mesh = doc["mesh"].get<std::string>();
        if (doc.contains("transform")) out.transform = headTransformFromJson(doc["transform"], context + ": transform");
        const Json& list = requireField(doc, "landmarks", context);
        if (!list.is_array()) throw Error(context + ": landmarks must be an array");
        const auto& catalogue = skinLandmarkCatalogue();
        std::map<std::string, int> seen;
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string where = context + ": landmarks[" + std::to_string(k) + "]";
            SkinLandmark l;
            l.name = requireField(list[k], "name", where).get<std::string>();
            if (std::find(catalogue.begin(), catalogue.end(), l.name) == catalogue.end())
                throw Error(where + ": unknown landmark '" + l.name + "'");
            if (seen[l.name]++) throw Error(where + ": landmark '" + l.name + "' given twice");
            l.position = vec3FromJson(requireField(list[k], "position", where), where + ": position");
            out.landmarks.push_back(std::move(l));
        }
        for (const std::string& name : catalogue)
            if (!seen.count(name)) throw Error(context + ": missing landmark '" + name + "'");
    } catch (const Json::exception& e) {
        throw Error(context + ": " + e.what());
    }
    return out;
}

SkinLandmarks readSkinLandmarks(const std::string& path) {
    return skinLandmarksFromJson(readJsonFile(path), path);
}

Json skinLandmarksToJson(const SkinLandmarks& s) {
    Json list = Json::array();
    for (const SkinLandmark& l : s.landmarks) list.push_back({{"name", l.name}, {"position", vec3ToJson(l.position)}});
    return {{"format", kSkinLandmarksFormat},
            {"mesh", s.mesh},
            {"units", "source"},
            {"transform", headTransformToJson(s.transform)},
            {"landmarks", std::move(list)}};
}

}  // namespace likeness::forensic

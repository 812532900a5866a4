#include "forensic/skin_landmarks.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/error.h"
#include "forensic/assets_directory.h"
#include "forensic/landmark_catalogue.h"

namespace likeness::forensic {

const std::vector<SkinLandmarkCatalogue>& skinLandmarkCatalogues() {
    static const std::vector<SkinLandmarkCatalogue> catalogues = [] {
        const std::string assets = assetsDirectory();
        std::vector<SkinLandmarkCatalogue> out;
        for (const char* name : kSkinLandmarkCatalogues) {
            SkinLandmarkCatalogue c{name, {}};
            const LandmarkCatalogue catalogue = loadLandmarkCatalogue(assets, name);
            for (const Landmark& l : catalogue.landmarks()) c.names.push_back(l.name);
            out.push_back(std::move(c));
        }
        return out;
    }();
    return catalogues;
}

const std::vector<std::string>& skinLandmarkCatalogue() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const SkinLandmarkCatalogue& c : skinLandmarkCatalogues())
            for (const std::string& name : c.names)
                if (std::find(n.begin(), n.end(), name) == n.end()) n.push_back(name);
        return n;
    }();
    return names;
}

const std::vector<std::string>& requiredSkinLandmarks() {
    return skinLandmarkCatalogues().front().names;
}

std::vector<std::string> coveredCatalogues(const std::vector<std::string>& names) {
    const std::set<std::string> have(names.begin(), names.end());
    std::vector<std::string> out;
    for (const SkinLandmarkCatalogue& c : skinLandmarkCatalogues())
        if (std::all_of(c.names.begin(), c.names.end(), [&](const std::string& n) { return have.count(n) > 0; }))
            out.push_back(c.catalogue);
    return out;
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
        std::map<std::string, SkinLandmark> byName;
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string where = context + ": landmarks[" + std::to_string(k) + "]";
            SkinLandmark l;
            l.name = requireField(list[k], "name", where).get<std::string>();
            if (std::find(catalogue.begin(), catalogue.end(), l.name) == catalogue.end())
                throw Error(where + ": unknown landmark '" + l.name +
                            "' (not in the rhine, manhein or helmer catalogue)");
            if (byName.count(l.name)) throw Error(where + ": landmark '" + l.name + "' given twice");
            l.position = vec3FromJson(requireField(list[k], "position", where), where + ": position");
            byName[l.name] = std::move(l);
        }
        for (const std::string& name : requiredSkinLandmarks())
            if (!byName.count(name))
                throw Error(context + ": missing landmark '" + name + "' (every Rhine landmark is required)");
        for (const std::string& name : catalogue) {
            auto it = byName.find(name);
            if (it != byName.end()) out.landmarks.push_back(std::move(it->second));
        }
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

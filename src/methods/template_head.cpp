#include "methods/template_head.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "spline/closest_parameter.h"
#include "spline/surface_json.h"

namespace likeness::methods {
namespace {

Json statisticsToJson(const FitDistances& d) {
    return {{"samples", d.samples}, {"rms", d.rms}, {"mean", d.mean}, {"max", d.max}};
}

FitDistances statisticsFromJson(const Json& j, const std::string& context) {
    FitDistances d;
    d.samples = requireField(j, "samples", context).get<int>();
    d.rms = requireField(j, "rms", context).get<double>();
    d.mean = requireField(j, "mean", context).get<double>();
    d.max = requireField(j, "max", context).get<double>();
    return d;
}

}  // namespace

const TemplateLandmark* TemplateHead::landmark(const std::string& name) const {
    for (const TemplateLandmark& l : landmarks)
        if (l.name == name) return &l;
    return nullptr;
}

TemplateBuild buildTemplate(const mesh::TriangleMesh& source, const forensic::SkinLandmarks& landmarks,
                            const TemplateBuildOptions& options) {
    mesh::TriangleMesh m = source;
    for (Vec3& p : m.positions) p = landmarks.transform.apply(p);
    m.normals.clear();
    if (!std::isnan(options.cropBelowY)) {
        const double slope = std::tan(options.cropTiltDeg * M_PI / 180.0);
        const auto below = [&](int v) { return m.positions[v].y() < options.cropBelowY - slope * m.positions[v].z(); };
        std::erase_if(m.faces, [&](const Eigen::Vector3i& f) { return below(f[0]) || below(f[1]) || below(f[2]); });
        if (m.faces.empty())
            throw Error("template build: no face of the mesh lies above the crop height " +
                        std::to_string(options.cropBelowY) + " mm");
    }
    HeadMeshFit fit = fitHeadToMesh(m, options.fit);

    TemplateBuild out;
    TemplateHead& t = out.head;
    t.sourceMesh = options.sourceMesh;
    t.transform = landmarks.transform;
    t.face = options.fit.face;
    t.report = fit.report;
    const spline::ClosestParameterFinder finder(fit.surface);
    std::map<std::string, Vec3> given;
    for (const forensic::SkinLandmark& l : landmarks.landmarks) given[l.name] = landmarks.transform.apply(l.position);
    for (const std::string& name : forensic::requiredSkinLandmarks())
        if (!given.count(name)) throw Error("template build: landmark '" + name + "' is missing");
    for (const std::string& name : forensic::skinLandmarkCatalogue()) {
        auto it = given.find(name);
        if (it == given.end()) continue;  // an optional (Manhein or Helmer) name not placed on this head
        const spline::ClosestParameterResult r = finder.find(it->second);
        t.landmarks.push_back({name, r.uv, it->second, r.distance});
    }
    t.surface = std::move(fit.surface);
    out.report = t.report;
    out.mesh = std::move(m);
    out.samples = std::move(fit.samples);
    return out;
}

std::vector<std::string> coveredCatalogues(const TemplateHead& head) {
    std::vector<std::string> names;
    for (const TemplateLandmark& l : head.landmarks) names.push_back(l.name);
    return forensic::coveredCatalogues(names);
}

Json templateToJson(const TemplateHead& t) {
    Json lms = Json::array();
    for (const TemplateLandmark& l : t.landmarks)
        lms.push_back({{"name", l.name},
                       {"uv", {l.uv.x(), l.uv.y()}},
                       {"skin", vec3ToJson(l.skin)},
                       {"distance_mm", l.distance}});
    const HeadFitReport& r = t.report;
    Json report = {{"rays", r.rays},
                   {"fit_samples", r.fitSamples},
                   {"unknowns", r.unknowns},
                   {"reparameterisations", r.reparameterisations},
                   {"time_ms", r.timeMs},
                   {"mesh_to_surface", statisticsToJson(r.meshToSurface)},
                   {"mesh_to_surface_face", statisticsToJson(r.meshToSurfaceFace)},
                   {"surface_to_mesh", statisticsToJson(r.surfaceToMesh)},
                   {"surface_to_mesh_face", statisticsToJson(r.surfaceToMeshFace)}};
    Json doc = {{"format", kTemplateFormat},
            {"units", "mm"},
            {"source", {{"mesh", t.sourceMesh}, {"transform", forensic::headTransformToJson(t.transform)}}},
            {"surface", spline::surfaceToJson(t.surface)},
            {"face_region", {{"min_z", t.face.minZ}, {"min_y", t.face.minY}, {"max_y", t.face.maxY}}},
            {"landmarks", std::move(lms)},
            {"fit_report", std::move(report)}};
    if (t.modes)
        doc["modes"] = {{"file", t.modesFile},
                        {"count", t.modes->count()},
                        {"unknowns", t.modes->dofs()},
                        {"source", t.modesSource}};
    return doc;
}

TemplateHead templateFromJson(const Json& doc, const std::string& context) {
    requireFormat(doc, kTemplateFormat, context);
    TemplateHead t;
    try {
        if (requireField(doc, "units", context) != "mm")
            throw Error(context + ": units must be \"mm\", got " + doc["units"].dump());
        const Json& src = requireField(doc, "source", context);
        t.sourceMesh = requireField(src, "mesh", context + ": source").get<std::string>();
        t.transform = forensic::headTransformFromJson(requireField(src, "transform", context + ": source"),
                                                      context + ": source: transform");
        t.surface = spline::surfaceFromJson(requireField(doc, "surface", context), context + ": surface");
        const Json& face = requireField(doc, "face_region", context);
        t.face.minZ = requireField(face, "min_z", context + ": face_region").get<double>();
        t.face.minY = requireField(face, "min_y", context + ": face_region").get<double>();
        t.face.maxY = requireField(face, "max_y", context + ": face_region").get<double>();
        const Json& list = requireField(doc, "landmarks", context);
        if (!list.is_array()) throw Error(context + ": landmarks must be an array");
        const auto& catalogue = forensic::skinLandmarkCatalogue();
        std::map<std::string, TemplateLandmark> byName;
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string where = context + ": landmarks[" + std::to_string(k) + "]";
            TemplateLandmark l;
            l.name = requireField(list[k], "name", where).get<std::string>();
            if (std::find(catalogue.begin(), catalogue.end(), l.name) == catalogue.end())
                throw Error(where + ": unknown landmark '" + l.name +
                            "' (not in the rhine, manhein or helmer catalogue)");
            if (byName.count(l.name)) throw Error(where + ": landmark '" + l.name + "' given twice");
            const Json& uv = requireField(list[k], "uv", where);
            if (!uv.is_array() || uv.size() != 2 || !uv[0].is_number() || !uv[1].is_number())
                throw Error(where + ": uv must be [u, v]");
            l.uv = Vec2(uv[0].get<double>(), uv[1].get<double>());
            if (!(l.uv.x() >= 0.0 && l.uv.x() <= 1.0 && l.uv.y() >= 0.0 && l.uv.y() <= 1.0))
                throw Error(where + ": uv must lie in [0,1] x [0,1]");
            l.skin = vec3FromJson(requireField(list[k], "skin", where), where + ": skin");
            l.distance = requireField(list[k], "distance_mm", where).get<double>();
            byName[l.name] = l;
        }
        for (const std::string& name : forensic::requiredSkinLandmarks())
            if (!byName.count(name))
                throw Error(context + ": missing landmark '" + name + "' (every Rhine landmark is required)");
        for (const std::string& name : catalogue) {
            auto it = byName.find(name);
            if (it != byName.end()) t.landmarks.push_back(it->second);
        }
        const Json& r = requireField(doc, "fit_report", context);
        const std::string rc = context + ": fit_report";
        t.report.rays = requireField(r, "rays", rc).get<int>();
        t.report.fitSamples = requireField(r, "fit_samples", rc).get<int>();
        t.report.unknowns = requireField(r, "unknowns", rc).get<std::vector<int>>();
        t.report.reparameterisations = requireField(r, "reparameterisations", rc).get<int>();
        t.report.timeMs = requireField(r, "time_ms", rc).get<double>();
        t.report.meshToSurface = statisticsFromJson(requireField(r, "mesh_to_surface", rc), rc);
        t.report.meshToSurfaceFace = statisticsFromJson(requireField(r, "mesh_to_surface_face", rc), rc);
        t.report.surfaceToMesh = statisticsFromJson(requireField(r, "surface_to_mesh", rc), rc);
        t.report.surfaceToMeshFace = statisticsFromJson(requireField(r, "surface_to_mesh_face", rc), rc);
    } catch (const Json::exception& e) {
        throw Error(context + ": " + e.what());
    }
    return t;
}

void writeTemplate(const std::string& path, const TemplateHead& head, const std::string& modesPath) {
    if (!head.modes) {
        writeJsonFile(path, templateToJson(head));
        return;
    }
    TemplateHead named = head;
    if (named.modesFile.empty()) named.modesFile = std::filesystem::path(path).stem().string() + ".modes.f32";
    writeModes(modesPath.empty() ? (std::filesystem::path(path).parent_path() / named.modesFile).string() : modesPath,
               *named.modes);
    writeJsonFile(path, templateToJson(named));
}

TemplateHead readTemplate(const std::string& path) {
    const Json doc = readJsonFile(path);
    TemplateHead t = templateFromJson(doc, path);
    if (doc.contains("modes")) {
        const std::string context = path + ": modes";
        try {
            const Json& m = doc["modes"];
            t.modesFile = requireField(m, "file", context).get<std::string>();
            t.modesSource = m.value("source", std::string());
            const int count = requireField(m, "count", context).get<int>();
            const auto dofs = requireField(m, "unknowns", context).get<std::vector<int>>();
            auto modes = std::make_shared<HeadModes>(
                readModes((std::filesystem::path(path).parent_path() / t.modesFile).string(), dofs, count));
            modes->checkMatches(t.surface, context);
            t.modes = std::move(modes);
        } catch (const Json::exception& e) {
            throw Error(context + ": " + e.what());
        }
    }
    return t;
}

}  // namespace likeness::methods

#include "reconstruction/reconstruction_report.h"

#include "core/error.h"
#include "core/sha256.h"
#include "reconstruction/face_uncertainty.h"
#include "reconstruction/missing_landmarks.h"

namespace likeness::reconstruction {
namespace {

Json fileInput(const std::string& path) {
    return {{"path", path}, {"sha256", sha256File(path)}};
}

Json inputsJson(const Case& c) {
    Json inputs{{"skull", fileInput(c.skullPath)}};
    if (!c.dowelsPath.empty()) inputs["dowels"] = fileInput(c.dowelsPath);
    if (!c.projectPath.empty()) inputs["project"] = fileInput(c.projectPath);
    if (c.method == methods::Method::HSpline) inputs["template"] = fileInput(c.templatePath);
    if (c.method == methods::Method::TemplateFree) inputs["network"] = fileInput(c.networkPath);
    Json tables = Json::array();
    for (const std::string& path : c.tableFiles) tables.push_back(fileInput(path));
    inputs["user_tables"] = tables;
    return inputs;
}

// Dowel i as placed, with its depth in every variant (and its residual where the method fits the tips).
Json dowelJson(const Case& c, const methods::ReconstructionMethod& method,
               const std::vector<methods::MethodFace>& faces, std::size_t i) {
    const forensic::Dowel& d = c.dowels.dowels[i];
    Json e{{"name", d.name},
           {"position", vec3ToJson(d.position)},
           {"direction", vec3ToJson(d.direction)},
           {"snap_mm", c.snapMm.at(i)}};
    e.update(method.dowelFigures(i));
    Json per = Json::object();
    for (std::size_t k = 0; k < c.variants.size(); ++k) {
        const DepthVariant& v = c.variants[k];
        Json depth{{"depth_mm", v.depths[i]}, {"source", v.sources[i]}};
        if (v.n[i]) depth["n"] = *v.n[i];
        if (i < faces[k].residualMm.size()) {
            depth["residual_mm"] = faces[k].residualMm[i];
            depth["normal_angle_deg"] = faces[k].normalAngleDeg[i];
        }
        per[v.name] = depth;
    }
    e["variants"] = per;
    return e;
}

Json variantJson(const Case& c, const DepthVariant& v, const methods::MethodFace& face) {
    Json fills = Json::array();
    for (const forensic::DepthFill& f : v.fills)
        fills.push_back(
            {{"landmark", f.landmark}, {"from", f.fromTableId}, {"depth_mm", f.depthMm}, {"reason", f.reason}});
    Json e{{"name", v.name},
           {"table", v.tableId},
           {"fill_policy", c.fillPolicy},
           {"fills", fills},
           {"faces", face.mesh.faceCount()},
           {"vertices", face.mesh.vertexCount()},
           {"ms", face.ms}};
    e.update(face.figures);
    if (!face.mesh.scalars.empty()) e["uncertainty"] = uncertaintySummary(face, c.dowels.dowels);
    return e;
}

}  // namespace

Json reconstructionReport(const Case& c, const methods::ReconstructionMethod& method,
                          const std::vector<methods::MethodFace>& faces) {
    if (faces.size() != c.variants.size())
        throw Error("report: " + std::to_string(faces.size()) + " faces for " + std::to_string(c.variants.size()) +
                    " variants");
    Json report{{"format", kReportFormat},
                {"units", "mm"},
                {"method", methods::methodName(c.method)},
                {"inputs", inputsJson(c)},
                {"setup", method.setupReport()},
                {"missing_landmarks", missingLandmarks(c.dowels)},
                {"setup_ms", method.setupMs()}};
    Json dowels = Json::array();
    for (std::size_t i = 0; i < c.dowels.dowels.size(); ++i) dowels.push_back(dowelJson(c, method, faces, i));
    report["dowels"] = dowels;
    Json variants = Json::array();
    for (std::size_t k = 0; k < c.variants.size(); ++k) variants.push_back(variantJson(c, c.variants[k], faces[k]));
    report["variants"] = variants;
    return report;
}

}  // namespace likeness::reconstruction

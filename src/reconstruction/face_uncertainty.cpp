#include "reconstruction/face_uncertainty.h"

#include <algorithm>
#include <memory>

#include "core/error.h"
#include "evaluation/uncertainty_calibration.h"

namespace likeness::reconstruction {

void attachUncertainty(std::vector<methods::MethodFace>& faces) {
    for (methods::MethodFace& f : faces)
        if (!f.sdMm.empty() && f.sdMm.size() == f.mesh.vertexCount()) f.mesh.scalars.push_back({"sd_mm", f.sdMm});
    if (faces.size() < 2) return;
    const mesh::TriangleMesh& first = faces.front().mesh;
    for (const methods::MethodFace& f : faces)
        if (f.mesh.vertexCount() != first.vertexCount()) return;
    if (first.normals.size() != first.vertexCount()) return;
    std::vector<float> spread(first.vertexCount());
    for (std::size_t i = 0; i < spread.size(); ++i) {
        double lo = 0.0, hi = 0.0;
        for (const methods::MethodFace& f : faces) {
            const double h = first.normals[i].dot(f.mesh.positions[i] - first.positions[i]);
            lo = std::min(lo, h);
            hi = std::max(hi, h);
        }
        spread[i] = static_cast<float>(hi - lo);
    }
    for (methods::MethodFace& f : faces) f.mesh.scalars.push_back({"variant_spread_mm", spread});
}

Json uncertaintySummary(const methods::MethodFace& face, const std::vector<forensic::Dowel>& dowels) {
    std::vector<evaluation::FaceLandmark> landmarks;
    for (const forensic::Dowel& d : dowels)
        if (!d.name.empty()) landmarks.push_back({d.name, d.position});
    std::unique_ptr<evaluation::FaceRegion> region;
    try {
        region = std::make_unique<evaluation::FaceRegion>(landmarks);
    } catch (const Error&) {
        region.reset();  // the whole face
    }
    Json out = Json::object();
    for (const mesh::VertexScalar& s : face.mesh.scalars) {
        Json rows = Json::array();
        for (const evaluation::SdSummary& r : evaluation::summariseSd(face.mesh, s.values, region.get()))
            rows.push_back({{"region", r.region}, {"vertices", r.vertices}, {"mean", r.meanMm}, {"p95", r.p95Mm}});
        out[s.name] = std::move(rows);
    }
    return out;
}

}  // namespace likeness::reconstruction

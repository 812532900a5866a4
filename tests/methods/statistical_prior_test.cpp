#include <catch2/catch.hpp>

#include <algorithm>

#include "forensic/skin_landmarks.h"
#include "methods/reconstructor.h"
#include "methods/template_head.h"
#include "methods/template_modes.h"
#include "mesh/mesh_reader.h"
#include "shared_data.h"
#include "spline/tessellate.h"

using namespace likeness;
using namespace likeness::methods;

namespace {

const TemplateHead& shippedTemplate() {
    static const TemplateHead head = readTemplate(std::string(LIKENESS_ASSETS_DIR) + "/templates/ict-head.json");
    return head;
}

// A synthetic case on the shipped template: the template made into another head of its model (known weights),
// moved by a similarity; the "skull" that head pulled inwards by a smooth depth field; Rhine's 32 dowels
// under the template's landmarks.
struct SyntheticCase {
    std::unique_ptr<forensic::SkullModel> skull;
    std::vector<forensic::Dowel> dowels;
    std::vector<double> depths;
    spline::HierarchicalSurface truth;
};

double depthField(const Vec3& p) { return 7.0 + 3.0 * std::sin(0.05 * p.x()) * std::cos(0.04 * p.y()); }

SyntheticCase syntheticCase(const TemplateHead& head) {
    SyntheticCase c;
    Eigen::VectorXd w(head.modes->count());
    for (int k = 0; k < w.size(); ++k) w[k] = (k % 3 == 0 ? 1.0 : -0.6) * (1.0 - 0.05 * k);
    c.truth = modelHead(head.surface, *head.modes, w);
    Similarity motion;
    motion.rotation = Eigen::AngleAxisd(0.15, Vec3(0.2, 1, 0.1).normalized()).toRotationMatrix();
    motion.scale = Vec3::Constant(0.97);
    motion.translation = Vec3(12, -8, 25);
    c.truth.transform(motion.linear(), motion.translation, motion.scale.x());
    mesh::TriangleMesh m = spline::tessellate(c.truth, {160, 160, true});
    for (std::size_t k = 0; k < m.positions.size(); ++k) m.positions[k] -= depthField(m.positions[k]) * m.normals[k];
    m.normals.clear();
    m.uvs.clear();
    c.skull = std::make_unique<forensic::SkullModel>(m);
    const std::vector<std::string>& rhine = forensic::requiredSkinLandmarks();
    for (const TemplateLandmark& l : head.landmarks) {
        if (std::find(rhine.begin(), rhine.end(), l.name) == rhine.end()) continue;
        const spline::SurfacePoint sp = c.truth.evaluate(l.uv.x(), l.uv.y());
        const double d = depthField(sp.position);
        forensic::Dowel dowel;
        dowel.name = l.name;
        dowel.position = sp.position - d * sp.normal;
        dowel.direction = sp.normal;
        dowel.hasDirection = true;
        c.dowels.push_back(dowel);
        c.depths.push_back(d);
    }
    return c;
}

}  // namespace

TEST_CASE("the shipped ICT template loads with its modes and every catalogue's landmarks", "[modes][template]") {
    const TemplateHead& head = shippedTemplate();
    REQUIRE(head.modes);
    CHECK(head.modes->count() == 5);
    CHECK(head.landmarks.size() == 95);
    CHECK(coveredCatalogues(head) == std::vector<std::string>{"rhine", "manhein", "helmer"});
    for (const TemplateLandmark& l : head.landmarks) CHECK(l.distance < 1.0);
    // Mode 1 moves the face by millimetres, not by nothing and not by centimetres.
    Eigen::VectorXd w = Eigen::VectorXd::Zero(1);
    w[0] = 1.0;
    const spline::HierarchicalSurface moved = modelHead(head.surface, *head.modes, w);
    double largest = 0.0;
    for (const TemplateLandmark& l : head.landmarks)
        largest = std::max(largest, (moved.evaluate(l.uv.x(), l.uv.y()).position - l.skin).norm());
    CHECK(largest > 0.5);
    CHECK(largest < 30.0);
}

TEST_CASE("with the prior the reconstruction meets every tip and refits a variant's weights", "[modes][reconstructor]") {
    const TemplateHead& head = shippedTemplate();
    const SyntheticCase c = syntheticCase(head);
    std::map<std::string, Vec2> uv;
    for (const TemplateLandmark& l : head.landmarks) uv[l.name] = l.uv;
    ReconstructionOptions options;
    options.modes = head.modes;
    Reconstructor r(head.surface, uv, *c.skull, c.dowels, c.depths, options);
    CHECK(r.modeCount() == 5);
    CHECK(r.priorReport()["kind"] == "modes");
    const Variant v = r.reconstruct(c.depths);
    REQUIRE(v.prior);
    CHECK(v.prior->converged);
    for (std::size_t i = 0; i < c.dowels.size(); ++i) CHECK(v.fit.residuals[i].distance < 0.01);
    // The statistical fit alone already lies near the true head at the tips (it is a head of the model).
    CHECK(v.prior->rmsMm < 3.0);
    // A fuller depth set moves the weights and the face outwards.
    std::vector<double> fuller = c.depths;
    for (double& d : fuller) d += 3.0;
    const Variant f = r.reconstruct(fuller);
    REQUIRE(f.prior);
    CHECK((f.prior->weights - v.prior->weights).norm() > 1e-3);
    const std::vector<float> sd = r.faceSd(v);
    REQUIRE(sd.size() == v.mesh.vertexCount());
    for (float s : sd) CHECK(s >= options.uncertainty.unexplainedSdMm - 1e-4);
    // Without the prior: the template alone, the tips still met.
    ReconstructionOptions none;
    Reconstructor plain(head.surface, uv, *c.skull, c.dowels, c.depths, none);
    CHECK(plain.priorReport()["kind"] == "none");
    const Variant p = plain.reconstruct(c.depths);
    CHECK_FALSE(p.prior);
    for (std::size_t i = 0; i < c.dowels.size(); ++i) CHECK(p.fit.residuals[i].distance < 0.01);
    CHECK(plain.faceSd(p).empty());
}

TEST_CASE("the projected modes reproduce the ICT model's own at its vertices", "[modes][template][shared]") {
    // The shipped template's build (tools/build_templates.sh), with its first 3 modes: at the face's
    // vertices the modes' displacement at each vertex's closest (u,v) against the model's own. Measured:
    // 0.146 mm rms for mode 1 (its own rms 2.71 mm); the tolerance, 0.25 mm and a tenth of the mode, leaves
    // room for the fit's rounding.
    const mesh::TriangleMesh mesh = mesh::readMesh(likeness::testing::sharedDataFile("ict-face-model/head-neutral.obj"));
    REQUIRE(mesh.vertexCount() == 11248);
    const forensic::SkinLandmarks landmarks =
        forensic::readSkinLandmarks(std::string(LIKENESS_ASSETS_DIR) + "/templates/ict-head-landmarks.json");
    TemplateBuildOptions options;
    options.cropBelowY = -120.0;
    options.cropTiltDeg = 25.0;
    const TemplateBuild build = buildTemplate(mesh, landmarks, options);
    const auto local = modesInTemplateFrame(
        landmarks.transform,
        readVertexModes(likeness::testing::sharedDataFile("ict-face-model/identity-modes.f32"), 11248, 3));
    const HeadModes modes = templateModes(build, local);
    const ModeFidelity f = modeFidelity(build.head.surface, modes, build.mesh, local, build.head.face);
    CHECK(f.vertices > 5000);
    for (std::size_t k = 0; k < f.rmsErrorMm.size(); ++k) {
        INFO("mode " << k + 1 << ": rms error " << f.rmsErrorMm[k] << " mm of " << f.rmsModeMm[k] << " mm");
        CHECK(f.rmsErrorMm[k] < 0.25);
        CHECK(f.rmsErrorMm[k] < 0.1 * f.rmsModeMm[k]);
    }
    // And the shipped template is this build: the same surface, landmark for landmark.
    for (const TemplateLandmark& l : shippedTemplate().landmarks)
        CHECK((build.head.surface.evaluate(l.uv.x(), l.uv.y()).position - l.skin).norm() < 1.0);
}

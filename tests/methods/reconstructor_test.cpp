// The H-spline reconstruction end to end on a synthetic case: a spherical "skull" inside the generic
// head, dowels standing radially whose tips lie a relief above the head. The fitted face must pass through
// every tip within 0.05 mm with its normal within 1° of the dowel; alignment recovers a known motion.
#include <catch2/catch.hpp>

#include "mesh/test_meshes.h"
#include "methods/reconstructor.h"
#include "spline/generic_head.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;

namespace {

struct SyntheticCase {
    spline::HierarchicalSurface head;
    std::map<std::string, Vec2> landmarkUv;
    std::vector<Dowel> dowels;
    std::vector<double> depths;
};

// Head refined like the demo: level 1 everywhere, level 2 over the face.
spline::HierarchicalSurface refinedHead() {
    spline::HierarchicalSurface head = spline::makeGenericHead();
    head.refineAll(0);
    std::vector<std::array<int, 2>> face;
    const spline::SurfaceDomain& d1 = head.domain(1);
    for (int cv = 0; cv < d1.cellsV; ++cv)
        for (int cu = 0; cu < d1.cellsU; ++cu) {
            const double u = (cu + 0.5) / d1.cellsU, v = (cv + 0.5) / d1.cellsV;
            if (u > 0.3 && u < 0.7 && v > 0.3 && v < 0.9) face.push_back({cu, cv});
        }
    head.refine(1, face);
    return head;
}

// `motion` moves the skull and dowels away from the template frame.
SyntheticCase makeCase(const RigidTransform& motion, const Vec3& centre) {
    SyntheticCase c;
    c.head = refinedHead();
    int k = 0;
    for (double u = 0.40; u <= 0.601; u += 0.05)
        for (double v = 0.42; v <= 0.78; v += 0.09) {
            const std::string name = "l" + std::to_string(k++);
            c.landmarkUv[name] = Vec2(u, v);
            const Vec3 p = c.head.evaluate(u, v).position;
            const Vec3 dir = (p - centre).normalized();
            Dowel d;
            d.name = name;
            d.position = motion.apply(centre + 60.0 * dir);
            d.direction = motion.applyToVector(dir);
            d.hasDirection = true;
            const double relief = 1.5 * std::sin(9 * u) * std::cos(7 * v);
            c.depths.push_back((p - centre).norm() - 60.0 + relief);
            c.dowels.push_back(d);
        }
    return c;
}

}  // namespace

TEST_CASE("Reconstruction passes through every tip, normal to its dowel, after recovering the motion",
          "[reconstruct]") {
    RigidTransform motion;
    motion.rotation = Eigen::AngleAxisd(0.3, Vec3(0.2, 1, 0.1).normalized()).toRotationMatrix();
    motion.translation = Vec3(14, -8, 30);
    const Vec3 centre(0, 40, 0);
    SyntheticCase c = makeCase(motion, centre);
    mesh::TriangleMesh sphere = mesh::test::icosphere(4, 60.0);
    for (Vec3& p : sphere.positions) p = motion.apply(p + centre);
    const SkullModel skull(sphere);

    ReconstructionOptions options;
    options.extraDowels = false;
    options.vaultDowels = false;  // the sphere is no braincase; the vault has its own test
    options.alignment.anisotropic = false;
    Reconstructor recon(c.head, c.landmarkUv, skull, c.dowels, c.depths, options);
    // The tips lie within the relief (1.5 mm) of the moved template, so the alignment is the motion.
    const Similarity& T = recon.alignment().transform;
    CHECK((T.rotation - motion.rotation).norm() < 0.02);
    CHECK(T.scale.x() == Approx(1.0).margin(0.02));
    CHECK((T.translation - motion.translation).norm() < 2.0);

    const Variant v = recon.reconstruct(c.depths);
    INFO(fitting::formatFitReport(v.fit));
    CHECK(v.fit.maxResidual < 0.05);
    CHECK(v.fit.maxNormalAngleDeg < 1.0);
    for (std::size_t i = 0; i < c.dowels.size(); ++i) {
        const Vec2 uv = recon.parameters()[i];
        const spline::SurfacePoint sp = v.surface.evaluate(uv.x(), uv.y());
        CHECK((sp.position - v.tips[i]).norm() < 0.05);
        CHECK(sp.normal.dot(c.dowels[i].direction) > std::cos(M_PI / 180));
    }
    CHECK(v.mesh.faceCount() > 0);

    // A second depth set refits through its own tips.
    std::vector<double> obese = c.depths;
    for (double& d : obese) d += 3.0;
    const Variant w = recon.reconstruct(obese);
    CHECK(w.fit.maxResidual < 0.05);
    CHECK((w.tips[0] - v.tips[0]).norm() == Approx(3.0).margin(1e-9));
}

TEST_CASE("Extra dowels join the fit and stay on the skull; unnamed dowels are associated", "[reconstruct]") {
    const Vec3 centre(0, 40, 0);
    SyntheticCase c = makeCase(RigidTransform{}, centre);
    // Two dowels lose their names: their (u,v) must come from association along their lines.
    c.dowels[3].name.clear();
    c.dowels[7].name.clear();
    mesh::TriangleMesh sphere = mesh::test::icosphere(4, 60.0);
    for (Vec3& p : sphere.positions) p += centre;
    const SkullModel skull(sphere);
    ReconstructionOptions options;
    options.extraDowels = true;
    Reconstructor recon(c.head, c.landmarkUv, skull, c.dowels, c.depths, options);
    CHECK(recon.extraDowels().size() > 20);
    for (const ExtraDowel& x : recon.extraDowels())
        CHECK((x.dowel.position - centre).norm() == Approx(60.0).margin(0.3));
    for (int i : {3, 7}) {
        const Vec2 expected = c.landmarkUv["l" + std::to_string(i)];
        CHECK((recon.parameters()[i] - expected).norm() < 0.01);  // tips lie ~1.5 mm off the template
    }
    const Variant v = recon.reconstruct(c.depths);
    INFO(fitting::formatFitReport(v.fit));
    for (std::size_t i = 0; i < c.dowels.size(); ++i) {
        CHECK(v.fit.residuals[i].distance < 0.05);
        CHECK(v.fit.residuals[i].normalAngleDeg < 1.0);
    }
    // Between the dowels the face stays near the template (no wild control points): every vertex of
    // the fitted face lies within 15 mm of the aligned template's surface at the same (u,v).
    double worst = 0;
    for (std::size_t k = 0; k < v.mesh.vertexCount(); ++k) {
        const Vec2 uv = v.mesh.uvs[k];
        const double d = (v.mesh.positions[k] - recon.alignedHead().evaluate(uv.x(), uv.y()).position).norm();
        worst = std::max(worst, d);
    }
    CHECK(worst < 15.0);
}

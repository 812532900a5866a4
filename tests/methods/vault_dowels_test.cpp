// Vault dowels on a synthetic case: a spherical "skull" whose cap pokes through the generic head's crown.
// Without them the face passes through the face dowels and the bone stands out of the scalp; with them
// the scalp lifts over the bone, and no vault dowel stands over missing bone.
#include <catch2/catch.hpp>

#include "mesh/test_meshes.h"
#include "methods/reconstructor.h"
#include "methods/vault_dowels.h"
#include "raycast/ray_scene.h"
#include "spline/generic_head.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;

namespace {

struct PokingCase {
    spline::HierarchicalSurface head = spline::makeGenericHead();
    std::map<std::string, Vec2> landmarkUv;
    std::vector<Dowel> dowels;
    std::vector<double> depths;
    Vec3 centre = Vec3::Zero();
    double radius = 60.0;
    Vec3 up = Vec3::UnitY();
    double capFrom = 0;  // height along `up` above which the sphere is the cap
};

// The sphere's top stands `poke` mm above the head's crown; face dowels stand radially on the sphere
// with their tips on the head.
PokingCase makeCase(double poke) {
    PokingCase c;
    // Levels as the default template's: level 1 everywhere, level 2 over the face.
    c.head.refineAll(0);
    std::vector<std::array<int, 2>> face;
    const spline::SurfaceDomain& d1 = c.head.domain(1);
    for (int cv = 0; cv < d1.cellsV; ++cv)
        for (int cu = 0; cu < d1.cellsU; ++cu) {
            const double u = (cu + 0.5) / d1.cellsU, v = (cv + 0.5) / d1.cellsV;
            if (u > 0.3 && u < 0.7 && v > 0.2 && v < 0.7) face.push_back({cu, cv});
        }
    c.head.refine(1, face);
    const Vec3 crown = c.head.evaluate(0.0, 1.0).position;
    Vec3 mid = Vec3::Zero();
    for (int i = 0; i < 16; ++i) mid += c.head.evaluate(i / 16.0, 0.5).position / 16.0;
    c.up = (crown - mid).normalized();
    c.centre = crown - (c.radius - poke) * c.up;
    c.capFrom = c.up.dot(crown) - 25.0;
    int k = 0;
    for (double u = 0.40; u <= 0.601; u += 0.05)
        for (double v = 0.30; v <= 0.60; v += 0.075) {
            const Vec3 p = c.head.evaluate(u, v).position;
            const Vec3 dir = (p - c.centre).normalized();
            const double depth = (p - c.centre).norm() - c.radius;
            if (depth < 2.0) continue;
            const std::string name = "l" + std::to_string(k++);
            c.landmarkUv[name] = Vec2(u, v);
            Dowel d;
            d.name = name;
            d.position = c.centre + c.radius * dir;
            d.direction = dir;
            d.hasDirection = true;
            c.dowels.push_back(d);
            c.depths.push_back(depth);
        }
    return c;
}

// How far the sphere's cap stands out of `face` (mm; negative: the scalp's least thickness over it),
// along rays from the sphere's centre.
double capPoke(const PokingCase& c, const mesh::TriangleMesh& sphere, const mesh::TriangleMesh& face) {
    const raycast::RayScene scene(face);
    double worst = -1e9;
    for (const Vec3& p : sphere.positions) {
        if (c.up.dot(p) < c.capFrom) continue;
        raycast::Ray ray;
        ray.origin = c.centre;
        ray.direction = (p - c.centre).normalized();
        const raycast::Hit hit = scene.intersect(ray);
        REQUIRE(hit.hit);
        worst = std::max(worst, c.radius - hit.distance);
    }
    return worst;
}

}  // namespace

TEST_CASE("vaultStartV is the ear-level landmarks' height, or the highest without them", "[reconstruct]") {
    CHECK(vaultStartV({{0.5, 0.53}, {0.45, 0.46}, {0.27, 0.44}, {0.73, 0.43}, {0.5, 0.13}}) == Approx(0.44));
    CHECK(vaultStartV({{0.5, 0.53}, {0.45, 0.46}, {0.55, 0.2}}) == Approx(0.53));
    // Around the seam: the face's centre at u = 0 and a lateral point at u = 0.8.
    CHECK(vaultStartV({{0.98, 0.6}, {0.02, 0.5}, {0.8, 0.41}, {0.2, 0.43}}) == Approx(0.43));
}

TEST_CASE("Vault dowels keep a skull that pokes through the template under the scalp", "[reconstruct]") {
    const PokingCase c = makeCase(8.0);
    REQUIRE(c.dowels.size() >= 10);
    mesh::TriangleMesh sphere = mesh::test::icosphere(4, c.radius);
    for (Vec3& p : sphere.positions) p += c.centre;
    const SkullModel skull(sphere);

    ReconstructionOptions off;
    off.extraDowels = false;
    off.vaultDowels = false;
    Reconstructor without(c.head, c.landmarkUv, skull, c.dowels, c.depths, off);
    const Variant bare = without.reconstruct(c.depths);
    const double pokeWithout = capPoke(c, sphere, bare.mesh);
    CHECK(pokeWithout > 4.0);

    ReconstructionOptions on = off;
    on.vaultDowels = true;
    Reconstructor with(c.head, c.landmarkUv, skull, c.dowels, c.depths, on);
    REQUIRE(with.vaultDowels().size() > 10);
    for (const Dowel& d : with.vaultDowels()) {
        CHECK((d.position - c.centre).norm() == Approx(c.radius).margin(0.3));
        CHECK(*d.depthMm >= on.vault.scalpMm);
        CHECK(d.set == "vault");
    }
    const Variant covered = with.reconstruct(c.depths);
    // The crown is shaped at level 0 alone, whose displacement fraction (0.5) the soft vault set shares,
    // so the pole is lifted most of the way, not all of it.
    const double pokeWith = capPoke(c, sphere, covered.mesh);
    INFO("poke without vault dowels " << pokeWithout << " mm, with " << pokeWith << " mm");
    CHECK(pokeWith < 1.0);
    CHECK(pokeWith < 0.2 * pokeWithout);
    for (std::size_t i = 0; i < c.dowels.size(); ++i) CHECK(covered.fit.residuals[i].distance < 0.05);
}

TEST_CASE("No vault dowel stands over missing bone", "[reconstruct]") {
    const PokingCase c = makeCase(8.0);
    mesh::TriangleMesh sphere = mesh::test::icosphere(4, c.radius);
    for (Vec3& p : sphere.positions) p += c.centre;
    // A hole in the top of the "vault": the faces within 30 mm of the top go.
    const Vec3 top = c.centre + c.radius * c.up;
    mesh::TriangleMesh holed = sphere;
    holed.faces.clear();
    for (const auto& f : sphere.faces) {
        const Vec3 m = (sphere.positions[f[0]] + sphere.positions[f[1]] + sphere.positions[f[2]]) / 3.0;
        if ((m - top).norm() > 30.0) holed.faces.push_back(f);
    }
    const SkullModel skull(holed);
    const spline::HierarchicalSurface& head = c.head;
    VaultDowelReport report;
    const std::vector<Dowel> vault = generateVaultDowels(skull, head, 0.6, {}, {}, &report);
    CHECK(report.droppedNoBone > 0);
    CHECK(!vault.empty());
    for (const Dowel& d : vault) CHECK((d.position - top).norm() > 29.0);
}

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "methods/cylinder_method.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A closed cylinder about the Y axis, radius r, from y = 0 to y = height, `segments` around (vertex k at
// angle 2πk/segments from +Z towards +X), `stacks` rings along the height, flat caps; oriented outward.
mesh::TriangleMesh cappedCylinder(double r, double height, int segments, int stacks) {
    mesh::TriangleMesh m;
    for (int s = 0; s <= stacks; ++s)
        for (int k = 0; k < segments; ++k) {
            const double a = 2 * kPi * k / segments;
            m.positions.emplace_back(r * std::sin(a), height * s / stacks, r * std::cos(a));
        }
    const int bottom = static_cast<int>(m.positions.size());
    m.positions.emplace_back(0, 0, 0);
    m.positions.emplace_back(0, height, 0);
    const auto at = [segments](int s, int k) { return s * segments + k % segments; };
    for (int s = 0; s < stacks; ++s)
        for (int k = 0; k < segments; ++k) {
            m.faces.emplace_back(at(s, k), at(s, k + 1), at(s + 1, k + 1));
            m.faces.emplace_back(at(s, k), at(s + 1, k + 1), at(s + 1, k));
        }
    for (int k = 0; k < segments; ++k) {
        m.faces.emplace_back(bottom, at(0, k + 1), at(0, k));
        m.faces.emplace_back(bottom + 1, at(stacks, k), at(stacks, k + 1));
    }
    return m;
}

// The frame of cappedCylinder: axis Y through the origin, anterior +Z, left +X.
CylinderFrame yFrame() {
    return CylinderFrame::fromAxes(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ());
}

// Dowels standing straight out of the cylinder of radius r at angle θ (radians) and height h.
Dowel radialDowel(const std::string& name, double r, double theta, double h) {
    Dowel d;
    d.name = name;
    d.direction = Vec3(std::sin(theta), 0, std::cos(theta));
    d.position = r * d.direction + Vec3(0, h, 0);
    d.hasDirection = true;
    return d;
}

std::vector<Dowel> ringOfDowels(double r) {
    // All below the default cap (70 mm on a 120 mm skull), so every one stands straight out in its own frame.
    return {radialDowel("glabella", r, 0, 65),
            radialDowel("mental-eminence", r, 0, 20),
            radialDowel("zygomatic-arch-l", r, kPi / 2, 60),
            radialDowel("zygomatic-arch-r", r, -kPi / 2, 60),
            radialDowel("gonion-l", r, 2.5, 30),
            radialDowel("gonion-r", r, -2.5, 30),
            radialDowel("opisthocranion", r, kPi, 50)};
}

double horizontal(const Vec3& p) {
    return std::hypot(p.x(), p.z());
}

CylinderOptions sideOnly() {
    CylinderOptions o;
    o.capRings = 0;
    o.neckLengthMm = 0;
    o.bandsFromDowels = false;
    return o;
}

}  // namespace

TEST_CASE("the cylinder projection of a coaxial cylinder skull is exact", "[forensic][cylinder]") {
    const double R = 50.0, depth = 6.0;
    const std::vector<Dowel> dowels = ringOfDowels(R);
    const std::vector<double> depths(dowels.size(), depth);

    SECTION("columns through the skull's vertices") {
        const SkullModel skull(cappedCylinder(R, 120.0, 72, 12));
        CylinderOptions o = sideOnly();
        o.frontHalfAngleDeg = 90;
        o.denseColumnDeg = o.coarseColumnDeg = 10;
        const CylinderMethod method(skull, yFrame(), dowels, o);
        CHECK(method.report().columns == 36);
        CHECK(method.report().hits + method.report().holesFilled == method.report().headVertices);
        CHECK(method.report().hits > 0.95 * method.report().headVertices);
        for (const Vec3& b : method.skullPoints()) CHECK(horizontal(b) == Approx(R).epsilon(1e-9));
        const CylinderVariant v = method.reconstruct(depths);
        REQUIRE(v.mesh.vertexCount() == method.skullPoints().size());
        for (std::size_t i = 0; i < v.mesh.vertexCount(); ++i) {
            CHECK(horizontal(v.mesh.positions[i]) == Approx(R + depth).epsilon(1e-9));
            CHECK(v.mesh.positions[i].y() == Approx(method.skullPoints()[i].y()).margin(1e-9));
        }
    }

    SECTION("the default layout: dense face sector and dense bands, a cap and a neck") {
        const SkullModel skull(cappedCylinder(R, 120.0, 1440, 24));  // chord sag 50 (1 - cos 0.125°) = 0.12 µm
        CylinderOptions o;
        o.bandsFromDowels = false;
        o.denseBands = {{40.0, 55.0}};
        const CylinderMethod method(skull, yFrame(), dowels, o);
        const std::vector<double>& h = method.rowHeights();
        const std::vector<double>& a = method.columnAngles();
        // Rows: 1.5 mm in the band, 4 mm elsewhere; columns 1.5° in front, 6° behind, symmetric.
        for (std::size_t i = 1; i < h.size(); ++i) {
            const double mid = 0.5 * (h[i] + h[i - 1]);
            if (mid > 0) CHECK(h[i] - h[i - 1] <= (mid > 40 && mid < 55 ? 1.5 : 4.0) + 1e-9);
        }
        const std::size_t zero = static_cast<std::size_t>(std::find(a.begin(), a.end(), 0.0) - a.begin());
        REQUIRE(2 * zero + 2 == a.size());  // θ = 0, θ = π and mirrored pairs
        CHECK(a.back() == Approx(kPi));
        for (std::size_t j = 1; j < a.size(); ++j) {
            const double mid = 0.5 * (a[j] + a[j - 1]);
            CHECK(a[j] - a[j - 1] <= (std::abs(mid) < 75 * kPi / 180 ? 1.5 : 6.0) * kPi / 180 + 1e-9);
            if (j <= 2 * zero) CHECK(a[j] == Approx(-a[2 * zero - j]).margin(1e-12));
        }
        CHECK(method.report().neckRows > 0);
        CHECK(method.report().capRings == 12);
        const CylinderVariant v = method.reconstruct(depths);
        const std::size_t firstHead = static_cast<std::size_t>(method.report().neckRows) * a.size();
        int side = 0;
        for (std::size_t k = 0; k < method.skullPoints().size(); ++k) {
            const Vec3& b = method.skullPoints()[k];
            const Vec3& s = v.mesh.positions[firstHead + k];
            const bool sideRow = (firstHead + k) / a.size() < static_cast<std::size_t>(method.report().rows);
            if (sideRow && b.y() > 1e-6) {  // on the wall, to the chord sag; the cap's rays slant
                ++side;
                CHECK(horizontal(b) == Approx(R).margin(2e-4));
                CHECK(horizontal(s) == Approx(R + depth).margin(2e-4));
                CHECK(s.y() == Approx(b.y()).margin(1e-9));
            } else {
                CHECK((s - b).norm() == Approx(depth).margin(1e-9));
            }
        }
        CHECK(side > 0.5 * method.report().headVertices);
        // The skin faces outward and is closed around the axis: every edge of the side rows has two faces.
        for (const Vec3i& f : v.mesh.faces) {
            const Vec3 p0 = v.mesh.positions[f[0]],
                       n = (v.mesh.positions[f[1]] - p0).cross(v.mesh.positions[f[2]] - p0);
            const Vec3 out(p0.x(), 0, p0.z());
            if (out.norm() > 1.0 && p0.y() < 100) CHECK(n.dot(out) > 0);
        }
    }
}

TEST_CASE("holes in the skull are covered from their neighbours", "[forensic][cylinder]") {
    const double R = 50.0, depth = 6.0;
    mesh::TriangleMesh broken = cappedCylinder(R, 120.0, 720, 60);
    // A patch of the wall over the left temple: 20°..60° round, 50..80 mm up.
    std::erase_if(broken.faces, [&](const Vec3i& f) {
        const Vec3 c = (broken.positions[f[0]] + broken.positions[f[1]] + broken.positions[f[2]]) / 3.0;
        const double a = std::atan2(c.x(), c.z()) * 180 / kPi;
        return c.y() > 50 && c.y() < 80 && a > 20 && a < 60 && horizontal(c) > R - 1;
    });
    const SkullModel skull(broken);
    const std::vector<Dowel> dowels = ringOfDowels(R);
    CylinderOptions o = sideOnly();
    const CylinderMethod method(skull, yFrame(), dowels, o);
    const CylinderReport& r = method.report();
    CHECK(r.holesFilled > 100);
    CHECK(r.hits + r.holesFilled == r.headVertices);
    const CylinderVariant v = method.reconstruct(std::vector<double>(dowels.size(), depth));
    // The grid stays whole: every quad of every row, all round.
    CHECK(v.mesh.faceCount() == static_cast<std::size_t>(2 * r.columns * (r.rows - 1)));
    for (std::size_t k = 0; k < method.skullPoints().size(); ++k) {
        if (!method.filled()[k]) continue;
        const Vec3& b = method.skullPoints()[k];
        if (b.y() > 1e-9 && b.y() < 120 - 1e-9) {  // the rays along the rims may graze past the lids
            CHECK(b.y() > 48);
            CHECK(b.y() < 82);
        }
        CHECK(horizontal(b) == Approx(R).margin(1e-3));  // the membrane spanned by a round rim is the wall
        CHECK(horizontal(v.mesh.positions[k]) == Approx(R + depth).margin(1e-3));
    }

    SECTION("without the fill the faces over the hole are left out") {
        CylinderOptions open = o;
        open.fillHoles = false;
        const CylinderVariant w =
            CylinderMethod(skull, yFrame(), dowels, open).reconstruct(std::vector<double>(dowels.size(), depth));
        CHECK(w.mesh.faceCount() < v.mesh.faceCount());
        CHECK(w.mesh.vertexCount() == v.mesh.vertexCount() - static_cast<std::size_t>(r.holesFilled));
    }
}

TEST_CASE("a user outline is filled even where its rays meet bone", "[forensic][cylinder]") {
    const double R = 50.0;
    // A skull with a 5 mm ridge on the right: an outline round it is spanned by its rim, so the ridge goes.
    mesh::TriangleMesh skull = cappedCylinder(R, 120.0, 720, 120);
    for (Vec3& p : skull.positions) {
        const double a = std::atan2(p.x(), p.z()), h = p.y();
        if (std::abs(a + 0.6) < 0.2 && std::abs(h - 60) < 10 && horizontal(p) > R - 1e-6) {
            p *= 1.1;
            p.y() = h;
        }
    }
    const std::vector<Vec2> outline{{-0.9, 45}, {-0.3, 45}, {-0.3, 75}, {-0.9, 75}};
    CylinderOptions o = sideOnly();
    const CylinderMethod plain(SkullModel(skull), yFrame(), ringOfDowels(R), o);
    o.fillOutlines = {outline};
    const CylinderMethod method(SkullModel(skull), yFrame(), ringOfDowels(R), o);
    int inside = 0;
    const std::vector<double>&a = method.columnAngles(), &h = method.rowHeights();
    for (double hh : h)
        for (double aa : a) inside += aa > -0.9 && aa < -0.3 && hh > 45 && hh < 75 ? 1 : 0;
    CHECK(method.report().outlineFilled == inside);
    CHECK(inside > 50);
    int onRidge = 0;
    for (std::size_t k = 0; k < method.skullPoints().size(); ++k) {
        const double aa = a[k % a.size()], hh = h[k / a.size()];
        if (aa > -0.9 && aa < -0.3 && hh > 45 && hh < 75) {
            CHECK(method.filled()[k]);
            CHECK(horizontal(method.skullPoints()[k]) == Approx(R).margin(1e-3));
            onRidge += horizontal(plain.skullPoints()[k]) > R + 4 ? 1 : 0;
        } else {
            CHECK(method.skullPoints()[k] == plain.skullPoints()[k]);
        }
    }
    CHECK(onRidge > 20);
    CylinderOptions bad = sideOnly();
    bad.fillOutlines = {{{0, 0}, {1, 1}}};
    CHECK_THROWS_AS(CylinderMethod(SkullModel(skull), yFrame(), ringOfDowels(R), bad), Error);
}

TEST_CASE("a dowel on the left never moves a vertex on the right", "[forensic][cylinder]") {
    const double R = 50.0;
    const SkullModel skull(cappedCylinder(R, 120.0, 720, 24));
    const std::vector<Dowel> dowels = ringOfDowels(R);
    for (CylinderDirectionFrame frame : {CylinderDirectionFrame::Cylindrical, CylinderDirectionFrame::Skull}) {
        CylinderOptions o;  // the default grid: neck, cap, midline columns
        o.directionFrame = frame;
        const CylinderMethod method(skull, yFrame(), dowels, o);
        CHECK(method.report().leftDowels == 2);
        CHECK(method.report().rightDowels == 2);
        CHECK(method.report().midlineDowels == 3);
        std::vector<double> depths(dowels.size(), 5.0);
        const CylinderVariant base = method.reconstruct(depths);
        for (const bool left : {true, false}) {
            std::vector<double> changed = depths;
            for (std::size_t i = 0; i < dowels.size(); ++i)
                if (dowels[i].name.ends_with(left ? "-l" : "-r")) changed[i] = 15.0;
            const CylinderVariant v = method.reconstruct(changed);
            int movedSame = 0;
            for (std::size_t i = 0; i < v.mesh.vertexCount(); ++i) {
                const double u = v.mesh.uvs[i].x();  // θ / 2π + 1/2
                const bool other = left ? u < 0.5 - 1e-9 : u > 0.5 + 1e-9 && u < 1.0 - 1e-9;
                if (other)
                    CHECK(v.mesh.positions[i] == base.mesh.positions[i]);
                else if ((v.mesh.positions[i] - base.mesh.positions[i]).norm() > 1.0)
                    ++movedSame;
            }
            CHECK(movedSame > 100);
        }
    }
    // A side with no dowel of its own and no midline dowel cannot be reconstructed.
    std::vector<Dowel> leftOnly{radialDowel("gonion-l", R, 2.5, 30)};
    CHECK_THROWS_AS(CylinderMethod(skull, yFrame(), leftOnly), Error);
}

TEST_CASE("the cylinder stands in the mid-sagittal plane, oriented by the named dowels", "[forensic][cylinder]") {
    // A cylinder skull 10 mm to the left and 5 mm forward of the origin; its front at z = 55, back at -45.
    mesh::TriangleMesh skull = cappedCylinder(50.0, 120.0, 36, 4);
    for (Vec3& p : skull.positions) p += Vec3(10, 0, 5);
    DowelSet dowels;
    const auto add = [&](const std::string& name, const Vec3& p) {
        Dowel d;
        d.name = name;
        d.position = p;
        dowels.dowels.push_back(d);
    };
    add("glabella", {10, 100, 55});
    add("mental-eminence", {10, 10, 55});
    add("zygomatic-arch-l", {60, 60, 5});
    add("zygomatic-arch-r", {-40, 60, 5});
    // The same case turned and moved: the frame follows it.
    const Mat3 Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const Vec3 shift(30, -20, 7);
    for (const bool moved : {false, true}) {
        mesh::TriangleMesh m = skull;
        DowelSet ds = dowels;
        if (moved) {
            for (Vec3& p : m.positions) p = Q * p + shift;
            for (Dowel& d : ds.dowels) d.position = Q * d.position + shift;
        }
        const CylinderFrame f = cylinderFrameFromDowels(m, ds);
        const Mat3 R = moved ? Q : Mat3::Identity();
        CHECK((f.up() - R * Vec3::UnitY()).norm() < 1e-12);
        CHECK((f.anterior() - R * Vec3::UnitZ()).norm() < 1e-12);
        CHECK((f.left() - R * Vec3::UnitX()).norm() < 1e-12);
        CHECK((f.origin - (moved ? Vec3(Q * Vec3(10, 0, 5) + shift) : Vec3(10, 0, 5))).norm() < 1e-9);
        CHECK(f.angle(ds.dowels[0].position) == Approx(0.0).margin(1e-12));
        CHECK(f.angle(ds.dowels[2].position) == Approx(kPi / 2));
        CHECK(f.angle(ds.dowels[3].position) == Approx(-kPi / 2));
        CHECK(f.height(ds.dowels[0].position) == Approx(100.0));
        CHECK(f.upFrom == "chin");
    }
    // Without a chin (a skull without mandible) the upper teeth set up.
    DowelSet noChin = dowels;
    noChin.dowels[1].name = "upper-lip-margin";
    const CylinderFrame upper = cylinderFrameFromDowels(skull, noChin);
    CHECK(upper.upFrom == "upper teeth");
    CHECK((upper.up() - Vec3::UnitY()).norm() < 1e-12);
    dowels.dowels.pop_back();  // no bilateral pair: no orientation
    CHECK_THROWS_AS(cylinderFrameFromDowels(skull, dowels), Error);
}

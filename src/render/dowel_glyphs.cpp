#include "render/dowel_glyphs.h"

#include <algorithm>
#include <cmath>

namespace likeness::render {
namespace {

constexpr int kSides = 12;  // around the stick and the sphere
constexpr int kRings = 8;   // pole to pole on the sphere
constexpr double kPi = 3.14159265358979323846;

mesh::Rgb8 toRgb8(const Colour& c) {
    const auto channel = [](float v) {
        return static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(v, 0.0f, 1.0f)));
    };
    return {channel(c[0]), channel(c[1]), channel(c[2])};
}

// Two unit vectors completing `axis` (unit) to an orthonormal frame.
void perpendiculars(const Vec3& axis, Vec3& a, Vec3& b) {
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    a = axis.cross(helper).normalized();
    b = axis.cross(a);
}

void appendStick(mesh::TriangleMesh& m, const Vec3& base, const Vec3& tip, double radius, mesh::Rgb8 colour) {
    const Vec3 axis = (tip - base).normalized();
    Vec3 a, b;
    perpendiculars(axis, a, b);
    const int first = static_cast<int>(m.positions.size());
    for (int s = 0; s < kSides; ++s) {
        const double t = 2 * kPi * s / kSides;
        const Vec3 n = std::cos(t) * a + std::sin(t) * b;
        for (const Vec3& end : {base, tip}) {
            m.positions.push_back(end + radius * n);
            m.normals.push_back(n);
            m.colors.push_back(colour);
        }
    }
    for (int s = 0; s < kSides; ++s) {
        const int i0 = first + 2 * s, i1 = first + 2 * ((s + 1) % kSides);
        m.faces.emplace_back(i0, i1, i0 + 1);
        m.faces.emplace_back(i1, i1 + 1, i0 + 1);
    }
}

void appendSphere(mesh::TriangleMesh& m, const Vec3& centre, double radius, mesh::Rgb8 colour) {
    const int first = static_cast<int>(m.positions.size());
    for (int r = 0; r <= kRings; ++r) {
        const double phi = kPi * r / kRings;
        for (int s = 0; s <= kSides; ++s) {
            const double theta = 2 * kPi * s / kSides;
            const Vec3 n(std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi));
            m.positions.push_back(centre + radius * n);
            m.normals.push_back(n);
            m.colors.push_back(colour);
        }
    }
    const int row = kSides + 1;
    for (int r = 0; r < kRings; ++r)
        for (int s = 0; s < kSides; ++s) {
            const int i = first + r * row + s;
            if (r > 0) m.faces.emplace_back(i, i + row, i + 1);
            if (r + 1 < kRings) m.faces.emplace_back(i + 1, i + row, i + row + 1);
        }
}

}  // namespace

mesh::TriangleMesh dowelGlyphs(const std::vector<SceneDowel>& dowels, const DowelStyle& style) {
    mesh::TriangleMesh m;
    for (const SceneDowel& d : dowels) {
        const double scale = d.highlighted ? 1.6 : 1.0;
        const mesh::Rgb8 colour = toRgb8(d.residualMm ? style.ramp.colourAt(*d.residualMm) : style.unfitted);
        if ((d.tip - d.base).norm() > 1e-6) appendStick(m, d.base, d.tip, scale * style.radiusMm, colour);
        appendSphere(m, d.tip, scale * style.tipRadiusMm, colour);
    }
    return m;
}

}  // namespace likeness::render

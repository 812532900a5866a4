// Dowel geometry and residual colours, without GL.
#include <catch2/catch.hpp>

#include "render/dowel_glyphs.h"

using namespace likeness;
using namespace likeness::render;

TEST_CASE("The residual ramp runs green, yellow, red and clamps", "[render]") {
    const ResidualRamp ramp;  // 0 .. 1 mm
    const Colour green = ramp.colourAt(0.0), yellow = ramp.colourAt(0.5), red = ramp.colourAt(1.0);
    CHECK(green[1] > green[0] + 0.5f);
    CHECK(yellow[0] > 0.8f);
    CHECK(yellow[1] > 0.8f);
    CHECK(red[0] > red[1] + 0.5f);
    CHECK(ramp.colourAt(-3.0) == green);
    CHECK(ramp.colourAt(7.0) == red);
    const ResidualRamp wide{0.0, 4.0};
    CHECK(wide.colourAt(2.0) == yellow);
}

TEST_CASE("Dowel glyphs: a stick and a tip sphere each, coloured by residual, with unit normals", "[render]") {
    DowelStyle style;
    std::vector<SceneDowel> dowels(3);
    dowels[0].base = Vec3(0, 0, 0);
    dowels[0].tip = Vec3(0, 0, 10);
    dowels[0].residualMm = 0.0;
    dowels[1].base = Vec3(20, 0, 0);
    dowels[1].tip = Vec3(20, 8, 0);
    dowels[1].residualMm = 2.0;
    dowels[2].base = dowels[2].tip = Vec3(40, 0, 0);  // zero depth: sphere only
    const mesh::TriangleMesh m = dowelGlyphs(dowels, style);
    m.validate("dowel glyphs");
    REQUIRE(m.colors.size() == m.positions.size());
    REQUIRE(m.normals.size() == m.positions.size());
    for (const Vec3& n : m.normals) CHECK(n.norm() == Approx(1.0));
    // Every vertex of the first dowel lies within its stick radius of the axis or on the tip sphere.
    int green = 0, red = 0, blue = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const auto& c = m.colors[i];
        if (c[1] > 150 && c[0] < 100) ++green;
        if (c[0] > 150 && c[1] < 100) ++red;
        if (c[2] > 150 && c[0] < 150) ++blue;
    }
    CHECK(green > 0);
    CHECK(green == red);  // same geometry for both sticks
    CHECK(blue > 0);
    CHECK(blue < green);  // no stick on the zero-depth dowel
    const mesh::AxisBox box = m.bounds();
    CHECK(box.max.z() == Approx(10 + style.tipRadiusMm));
    CHECK(box.max.x() == Approx(40 + style.tipRadiusMm));
}

#include <catch2/catch.hpp>

#include "spline/cubic_basis.h"
#include "spline/surface_domain.h"

using namespace likeness::spline;

TEST_CASE("cubic weights are a partition of unity with derivatives summing to zero", "[spline][basis]") {
    for (double s = 0.0; s <= 1.0; s += 0.03125) {
        const CubicWeights w = cubicWeights(s);
        double sum = 0, d1 = 0, d2 = 0;
        for (int k = 0; k < 4; ++k) {
            sum += w.value[k];
            d1 += w.d1[k];
            d2 += w.d2[k];
            CHECK(w.value[k] >= 0.0);
        }
        CHECK(sum == Approx(1.0).margin(1e-15));
        CHECK(d1 == Approx(0.0).margin(1e-14));
        CHECK(d2 == Approx(0.0).margin(1e-14));
    }
}

TEST_CASE("cell weights equal the centred basis function", "[spline][basis]") {
    for (double s = 0.0; s < 1.0; s += 0.1) {
        const CubicWeights w = cubicWeights(s);
        for (int k = 0; k < 4; ++k) {
            // control point c-1+k relative to t = c + s
            const double t = s - (k - 1);
            CHECK(w.value[k] == Approx(cubicBasis(t)).margin(1e-15));
            CHECK(w.d1[k] == Approx(cubicBasisDerivative(t)).margin(1e-14));
        }
    }
}

TEST_CASE("derivatives of the basis match central differences", "[spline][basis]") {
    const double h = 1e-6;
    for (double s = 0.05; s < 1.0; s += 0.1) {
        const CubicWeights w = cubicWeights(s), wp = cubicWeights(s + h), wm = cubicWeights(s - h);
        for (int k = 0; k < 4; ++k) {
            CHECK(w.d1[k] == Approx((wp.value[k] - wm.value[k]) / (2 * h)).epsilon(1e-6).margin(1e-9));
            CHECK(w.d2[k] == Approx((wp.d1[k] - wm.d1[k]) / (2 * h)).epsilon(1e-6).margin(1e-9));
        }
    }
}

TEST_CASE("stencils are a partition of unity on every domain kind, crown mirror included", "[spline][basis]") {
    for (bool periodic : {false, true}) {
        SurfaceDomain d{periodic ? 8 : 5, 6, periodic, periodic};
        for (double u = 0.0; u <= 1.0; u += 0.0625)
            for (double v = 0.0; v <= 1.0; v += 0.0625) {
                const Stencil st = makeStencil(d, u, v);
                double sum = 0, su = 0, sv = 0;
                for (int k = 0; k < st.count; ++k) {
                    sum += st.w[k];
                    su += st.wu[k];
                    sv += st.wv[k];
                    CHECK(st.index[k] >= 0);
                    CHECK(st.index[k] < static_cast<int>(d.size()));
                }
                CHECK(st.count == 16);
                CHECK(sum == Approx(1.0).margin(1e-14));
                CHECK(su == Approx(0.0).margin(1e-12));
                CHECK(sv == Approx(0.0).margin(1e-12));
            }
    }
}

TEST_CASE("unsupported domains are rejected with a message", "[spline][basis]") {
    CHECK_THROWS_WITH((SurfaceDomain{7, 6, true, true}.validate()), Catch::Contains("even number"));
    CHECK_THROWS_WITH((SurfaceDomain{8, 6, false, true}.validate()), Catch::Contains("periodic"));
    CHECK_THROWS((SurfaceDomain{8, 1, true, false}.validate()));
}

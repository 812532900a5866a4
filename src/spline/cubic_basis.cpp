// Uniform cubic B-spline blending functions (the B_u, B_v of seed 002 equation 5) and their
// derivatives (Appendix A, equation 9).
#include "spline/cubic_basis.h"

#include <cmath>

namespace likeness::spline {

CubicWeights cubicWeights(double s) {
    const double s2 = s * s, r = 1.0 - s;
    CubicWeights w;
    w.value = cubicValues(s);
    w.d1 = {-r * r / 2.0, (3.0 * s2 - 4.0 * s) / 2.0, (-3.0 * s2 + 2.0 * s + 1.0) / 2.0, s2 / 2.0};
    w.d2 = {r, 3.0 * s - 2.0, -3.0 * s + 1.0, s};
    return w;
}

double cubicBasis(double t) {
    const double a = std::abs(t);
    if (a >= 2.0) return 0.0;
    if (a >= 1.0) {
        const double r = 2.0 - a;
        return r * r * r / 6.0;
    }
    return (3.0 * a * a * a - 6.0 * a * a + 4.0) / 6.0;
}

double cubicBasisDerivative(double t) {
    const double a = std::abs(t);
    const double sign = t < 0.0 ? -1.0 : 1.0;
    if (a >= 2.0) return 0.0;
    if (a >= 1.0) {
        const double r = 2.0 - a;
        return -sign * r * r / 2.0;
    }
    return sign * (9.0 * a * a - 12.0 * a) / 6.0;
}

}  // namespace likeness::spline

#pragma once
// The uniform cubic B-spline basis. With knots at the integers, the basis function of control
// point i is B(t - i), centred on its Greville abscissa t = i, with support [i-2, i+2].

#include <array>

namespace likeness::spline {

// Weights of the four control points c-1, c, c+1, c+2 that act on knot cell c, at local
// coordinate s = t - c (s in [0,1] inside the cell; other values extrapolate the cell's polynomial).
struct CubicWeights {
    std::array<double, 4> value;  // sum to 1 (partition of unity)
    std::array<double, 4> d1;     // d/ds
    std::array<double, 4> d2;     // d²/ds²
};

CubicWeights cubicWeights(double s);
// The values alone (bitwise those of cubicWeights); inline, as every evaluation calls it twice.
inline std::array<double, 4> cubicValues(double s) {
    constexpr double kSixth = 1.0 / 6.0;
    const double s2 = s * s, s3 = s2 * s, r = 1.0 - s;
    return {r * r * r * kSixth, (3.0 * s3 - 6.0 * s2 + 4.0) * kSixth, (-3.0 * s3 + 3.0 * s2 + 3.0 * s + 1.0) * kSixth,
            s3 * kSixth};
}

// The centred basis function B(t) and its derivatives (zero outside [-2, 2]).
double cubicBasis(double t);
double cubicBasisDerivative(double t);

}  // namespace likeness::spline

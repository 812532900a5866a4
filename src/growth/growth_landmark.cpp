// Keyframe interpolation. Smooth: Fritsch & Carlson, "Monotone piecewise cubic interpolation", SIAM J.
// Numer. Anal. 17(2), 1980 — three-point slopes, limited so that each coordinate stays monotone between
// keyframes where the data are; with two keyframes it is the linear interpolant.
#include "growth/growth_landmark.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"

namespace likeness::growth {
namespace {

// Slopes (per year) at keyframe k of each coordinate, Fritsch-Carlson limited.
Vec3 hermiteSlope(const std::vector<Keyframe>& keys, std::size_t k) {
    const std::size_t n = keys.size();
    const auto secant = [&](std::size_t i) {
        return Vec3((keys[i + 1].position - keys[i].position) / (keys[i + 1].age - keys[i].age));
    };
    if (k == 0) return secant(0);
    if (k == n - 1) return secant(n - 2);
    const Vec3 before = secant(k - 1), after = secant(k);
    const double h0 = keys[k].age - keys[k - 1].age, h1 = keys[k + 1].age - keys[k].age;
    Vec3 m;
    for (int c = 0; c < 3; ++c) {
        // Weighted harmonic mean of the secants (Fritsch-Butland form): zero at a local extremum.
        if (before[c] * after[c] <= 0.0) {
            m[c] = 0.0;
            continue;
        }
        const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
        m[c] = (w0 + w1) / (w0 / before[c] + w1 / after[c]);
    }
    return m;
}

}  // namespace

Vec3 positionAt(const GrowthLandmark& landmark, double age, Interpolation interpolation) {
    const std::vector<Keyframe>& keys = landmark.keyframes;
    assert(!keys.empty());
    if (keys.size() == 1) return keys[0].position;
    const std::size_t n = keys.size();
    if (age <= keys.front().age || age >= keys.back().age) {
        const bool before = age <= keys.front().age;
        const std::size_t k = before ? 0 : n - 1;
        const Vec3 slope = interpolation == Interpolation::Smooth
                               ? hermiteSlope(keys, k)
                               : Vec3((keys[before ? 1 : n - 1].position - keys[before ? 0 : n - 2].position) /
                                      (keys[before ? 1 : n - 1].age - keys[before ? 0 : n - 2].age));
        return keys[k].position + (age - keys[k].age) * slope;
    }
    // The segment [k, k+1] holding the age.
    const auto it =
        std::upper_bound(keys.begin(), keys.end(), age, [](double a, const Keyframe& key) { return a < key.age; });
    const std::size_t k = static_cast<std::size_t>(it - keys.begin()) - 1;
    const double h = keys[k + 1].age - keys[k].age;
    const double t = (age - keys[k].age) / h;
    const Vec3& p0 = keys[k].position;
    const Vec3& p1 = keys[k + 1].position;
    if (interpolation == Interpolation::Linear) return p0 + t * (p1 - p0);
    const Vec3 m0 = hermiteSlope(keys, k), m1 = hermiteSlope(keys, k + 1);
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * h * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * h * m1;
}

Vec3 growthVector(const GrowthLandmark& landmark, double fromAge, double toAge, Interpolation interpolation) {
    return positionAt(landmark, toAge, interpolation) - positionAt(landmark, fromAge, interpolation);
}

bool coversAges(const GrowthLandmark& landmark, double fromAge, double toAge) {
    if (landmark.keyframes.empty()) return false;
    const double lo = landmark.keyframes.front().age - 1e-9, hi = landmark.keyframes.back().age + 1e-9;
    return fromAge >= lo && fromAge <= hi && toAge >= lo && toAge <= hi;
}

std::string interpolationName(Interpolation interpolation) {
    return interpolation == Interpolation::Smooth ? "smooth" : "linear";
}

Interpolation parseInterpolation(const std::string& name, const std::string& context) {
    if (name == "linear") return Interpolation::Linear;
    if (name == "smooth") return Interpolation::Smooth;
    throw Error(context + ": interpolation must be \"linear\" or \"smooth\" (got \"" + name + "\")");
}

}  // namespace likeness::growth

#pragma once
// Growth landmarks (seed 002, "Craniofacial Growth"): a vertex of the mesh, a name, and the landmark's
// positions at two or more ages. The growth vector Δl between any two ages is interpolated from these
// keyframes, forwards or backwards in time.

#include <optional>
#include <string>
#include <vector>

#include "core/types.h"

namespace likeness::growth {

// The oldest age growth takes or gives, years: past a human life an age is a typing mistake (an age of
// 1e308 made infinite vertices).
constexpr double kMaxAgeYears = 120.0;

// Whether `years` is an age growth takes: 0 to kMaxAgeYears (false for NaN); every reader of an age checks it.
inline bool plausibleAge(double years) { return years >= 0.0 && years <= kMaxAgeYears; }
// "from 0 to 120 years", for the messages refusing an age.
inline std::string ageRangeText() { return "from 0 to " + std::to_string(int(kMaxAgeYears)) + " years"; }

// A landmark's position (mm, mesh coordinates) at an age (years).
struct Keyframe {
    double age = 0.0;
    Vec3 position = Vec3::Zero();
};

struct GrowthLandmark {
    std::string name;
    int vertex = -1;                  // index into the mesh's vertices
    std::vector<Keyframe> keyframes;  // strictly ascending ages; at least one
    std::optional<double> radiusMm;   // falloff radius of its automatic weights (AutoWeightOptions otherwise)
};

// How positions between keyframes are interpolated.
enum class Interpolation {
    Linear,  // piecewise linear
    Smooth,  // monotone piecewise cubic Hermite per coordinate (Fritsch-Carlson): C1, no overshoot
};

// The position at `age`. Between keyframes by `interpolation`; outside their range the end velocity
// continues (linear extrapolation); with a single keyframe the position is constant.
Vec3 positionAt(const GrowthLandmark& landmark, double age, Interpolation interpolation);

// The growth vector Δl = position(toAge) - position(fromAge), mm; exactly -Δl with the ages swapped.
Vec3 growthVector(const GrowthLandmark& landmark, double fromAge, double toAge, Interpolation interpolation);

// Whether both ages lie within the landmark's keyframe range (no extrapolation), to a 1e-9 year margin.
bool coversAges(const GrowthLandmark& landmark, double fromAge, double toAge);

// "linear" / "smooth"; parsing throws Error naming `context` for any other word.
std::string interpolationName(Interpolation interpolation);
Interpolation parseInterpolation(const std::string& name, const std::string& context);

}  // namespace likeness::growth

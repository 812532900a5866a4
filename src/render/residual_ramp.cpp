#include "render/residual_ramp.h"

#include <algorithm>

namespace likeness::render {

Eigen::Vector3f ResidualRamp::colourAt(double residualMm) const {
    const Eigen::Vector3f green(0.10f, 0.75f, 0.20f), yellow(0.95f, 0.85f, 0.10f), red(0.90f, 0.12f, 0.10f);
    const double span = std::max(redMm - greenMm, 1e-12);
    const float t = static_cast<float>(std::clamp((residualMm - greenMm) / span, 0.0, 1.0));
    return t < 0.5f ? Eigen::Vector3f(green + (yellow - green) * (2 * t))
                    : Eigen::Vector3f(yellow + (red - yellow) * (2 * t - 1));
}

}  // namespace likeness::render

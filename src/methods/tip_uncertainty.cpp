#include "methods/tip_uncertainty.h"

#include <algorithm>
#include <cmath>

namespace likeness::methods {

double TipUncertainty::sigma(double depthMm, std::optional<double> tableSdMm) const {
    const double depthSd = tableSdMm && *tableSdMm > 0.0 ? *tableSdMm
                                                         : std::max(relativeDepthSd * std::abs(depthMm), minDepthSdMm);
    return std::sqrt(depthSd * depthSd + placementMm * placementMm);
}

}  // namespace likeness::methods

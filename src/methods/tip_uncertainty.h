#pragma once
// The uncertainty (one standard deviation, mm) of a dowel tip for the statistical fit: the spread of its
// tissue depth and the error of placing the dowel, added in quadrature,
//   sigma = sqrt(depthSd² + placementMm²).
// depthSd is the table's printed SD where there is one; otherwise relativeDepthSd times the depth, at
// least minDepthSdMm. The default 0.22 is the median coefficient of variation (SD / mean) of the 198
// cells of Manhein's tables that print both (assets/tissue-depth/c1, c2); Rhine's tables print no SD.
// The placement default, 1.5 mm, is an assumed error along the dowel of a careful manual placement (not
// measured).
//
// Across the dowel the statistical fit asks how far the template point a tip pulls may lie beside it along
// the skin: a template landmark placed by eye on a head without its skull is uncertain by landmarkAcrossMm
// (one SD; the default, 10 mm, was set from the named tips' misfits on mean-skull-skin, 3-21 mm, and the
// same landmarks placed on the ICT and CGAL heads, 5-33 mm apart in the template frame: a choice made on
// the tuning case); a point found along the dowel's line, or a vault dowel's, is free across.

#include <optional>

namespace likeness::methods {

struct TipUncertainty {
    double relativeDepthSd = 0.22;
    double minDepthSdMm = 1.0;
    double placementMm = 1.5;
    double landmarkAcrossMm = 10.0;
    double freeAcrossMm = 1e3;
    // The face's SD adds, in quadrature to the posterior's, what the model cannot explain (a face beyond
    // its modes, the template's own error). 5.3 mm is the mean, over the two depth sources, of the SD that
    // mean-skull-skin's faces miss (likeness_bench_prior, measured with 10 modes before the count was set to
    // 5: 4.4 mm with oracle depths, 6.1 mm with Rhine's); chosen there and validated on cthead.
    double unexplainedSdMm = 5.3;

    double sigma(double depthMm, std::optional<double> tableSdMm = std::nullopt) const;
};

}  // namespace likeness::methods

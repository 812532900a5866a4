#pragma once
// The colour of a fit residual: green at `greenMm`, yellow halfway, red at `redMm` and beyond.

#include <Eigen/Core>

namespace likeness::render {

struct ResidualRamp {
    double greenMm = 0.0;  // residuals at or below: pure green
    double redMm = 1.0;    // residuals at or above: pure red; > greenMm

    // sRGB colour in [0, 1] for a residual in mm (linear in the residual along green → yellow → red).
    Eigen::Vector3f colourAt(double residualMm) const;
};

}  // namespace likeness::render

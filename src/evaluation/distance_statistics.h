#pragma once
// Area-weighted statistics of signed surface distances: the figures `likeness eval` reports per
// direction and region.

#include <cstddef>
#include <span>

namespace likeness::evaluation {

// Statistics of one set of weighted signed distances (mm). Absolute figures use |d|; shares are of area.
struct DistanceStatistics {
    std::size_t samples = 0;
    double area = 0.0;          // total weight, mm²
    double meanAbsolute = 0.0;  // sum w|d| / sum w
    double rms = 0.0;           // sqrt(sum w d² / sum w)
    double median = 0.0;        // weighted 50th percentile of |d| (weightedQuantile)
    double p95 = 0.0;           // weighted 95th percentile of |d|
    double max = 0.0;           // largest |d|
    double within2_5mm = 0.0;   // share of area with |d| <= 2.5 mm, 0..1
    double within5mm = 0.0;     // share of area with |d| <= 5 mm, 0..1
    double signedMean = 0.0;    // sum w d / sum w: > 0 when the reconstruction lies outside the truth on average
};

// The weighted q-quantile (0 <= q <= 1) of `values`: the smallest value v such that the values <= v carry
// at least q of the total weight (the lower quantile; no interpolation). Weights >= 0 with a positive sum;
// sizes equal. O(n log n).
double weightedQuantile(std::span<const double> values, std::span<const double> weights, double q);

// The statistics of `signedDistances` weighted by `weights` (same size, weights >= 0). Empty input gives
// all zeros with samples == 0.
DistanceStatistics distanceStatistics(std::span<const double> signedDistances, std::span<const double> weights);

}  // namespace likeness::evaluation

#include "evaluation/distance_statistics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <vector>

namespace likeness::evaluation {
namespace {

// The weighted lower q-quantile of values sorted ascending, with their cumulative weights.
double sortedQuantile(const std::vector<double>& sorted, const std::vector<double>& cumulative, double q) {
    const double target = q * cumulative.back();
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
    const auto k = static_cast<std::size_t>(
        std::min<std::ptrdiff_t>(it - cumulative.begin(), static_cast<std::ptrdiff_t>(sorted.size()) - 1));
    return sorted[k];
}

struct SortedWeights {
    std::vector<double> values;
    std::vector<double> cumulative;
};

SortedWeights sortWeighted(std::span<const double> values, std::span<const double> weights) {
    assert(values.size() == weights.size() && !values.empty());
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    SortedWeights s;
    s.values.reserve(values.size());
    s.cumulative.reserve(values.size());
    double sum = 0.0;
    for (std::size_t i : order) {
        sum += weights[i];
        s.values.push_back(values[i]);
        s.cumulative.push_back(sum);
    }
    return s;
}

}  // namespace

double weightedQuantile(std::span<const double> values, std::span<const double> weights, double q) {
    assert(q >= 0.0 && q <= 1.0);
    const SortedWeights s = sortWeighted(values, weights);
    assert(s.cumulative.back() > 0.0);
    return sortedQuantile(s.values, s.cumulative, q);
}

DistanceStatistics distanceStatistics(std::span<const double> signedDistances, std::span<const double> weights) {
    assert(signedDistances.size() == weights.size());
    DistanceStatistics st;
    st.samples = signedDistances.size();
    if (signedDistances.empty()) return st;
    std::vector<double> absolute(signedDistances.size());
    double w = 0.0, abs = 0.0, sq = 0.0, sgn = 0.0, in25 = 0.0, in5 = 0.0;
    for (std::size_t i = 0; i < signedDistances.size(); ++i) {
        const double d = signedDistances[i], a = std::abs(d), wi = weights[i];
        absolute[i] = a;
        w += wi;
        abs += wi * a;
        sq += wi * d * d;
        sgn += wi * d;
        if (a <= 2.5) in25 += wi;
        if (a <= 5.0) in5 += wi;
        st.max = std::max(st.max, a);
    }
    st.area = w;
    if (!(w > 0.0)) return st;
    st.meanAbsolute = abs / w;
    st.rms = std::sqrt(sq / w);
    st.signedMean = sgn / w;
    st.within2_5mm = in25 / w;
    st.within5mm = in5 / w;
    const SortedWeights s = sortWeighted(absolute, weights);
    st.median = sortedQuantile(s.values, s.cumulative, 0.5);
    st.p95 = sortedQuantile(s.values, s.cumulative, 0.95);
    return st;
}

}  // namespace likeness::evaluation

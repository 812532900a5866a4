#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "evaluation/distance_statistics.h"

using namespace likeness::evaluation;

TEST_CASE("weighted quantiles are the lower quantiles of a hand case", "[forensic][statistics]") {
    const std::vector<double> values = {5.0, 1.0, 3.0};
    const std::vector<double> weights = {1.0, 2.0, 1.0};  // sorted: 1 (w 2), 3 (w 1), 5 (w 1); total 4
    CHECK(weightedQuantile(values, weights, 0.0) == 1.0);
    CHECK(weightedQuantile(values, weights, 0.5) == 1.0);  // 1 carries exactly half
    CHECK(weightedQuantile(values, weights, 0.51) == 3.0);
    CHECK(weightedQuantile(values, weights, 0.75) == 3.0);
    CHECK(weightedQuantile(values, weights, 0.95) == 5.0);
    CHECK(weightedQuantile(values, weights, 1.0) == 5.0);
    // Equal weights: the lower median of 1..4 is 2.
    const std::vector<double> four = {4.0, 2.0, 3.0, 1.0}, ones(4, 1.0);
    CHECK(weightedQuantile(four, ones, 0.5) == 2.0);
}

TEST_CASE("distance statistics of a hand case", "[forensic][statistics]") {
    const std::vector<double> d = {-1.0, 2.0, -3.0, 4.0};
    SECTION("equal weights") {
        const DistanceStatistics s = distanceStatistics(d, std::vector<double>(4, 0.5));
        CHECK(s.samples == 4);
        CHECK(s.area == 2.0);
        CHECK(s.meanAbsolute == Approx(2.5));
        CHECK(s.rms == Approx(std::sqrt(30.0 / 4.0)));
        CHECK(s.signedMean == Approx(0.5));
        CHECK(s.median == 2.0);
        CHECK(s.p95 == 4.0);
        CHECK(s.max == 4.0);
        CHECK(s.within2_5mm == Approx(0.5));
        CHECK(s.within5mm == 1.0);
    }
    SECTION("unequal weights") {
        const DistanceStatistics s = distanceStatistics(d, std::vector<double>{3.0, 1.0, 1.0, 1.0});
        CHECK(s.meanAbsolute == Approx(2.0));              // (3 + 2 + 3 + 4) / 6
        CHECK(s.signedMean == Approx(0.0).margin(1e-15));  // (-3 + 2 - 3 + 4) / 6
        CHECK(s.median == 1.0);                            // |-1| carries half the weight
        CHECK(s.within2_5mm == Approx(4.0 / 6.0));
    }
    SECTION("the 2.5 and 5 mm shares include their bounds") {
        const DistanceStatistics s =
            distanceStatistics(std::vector<double>{2.5, -5.0, 5.0001}, std::vector<double>(3, 1.0));
        CHECK(s.within2_5mm == Approx(1.0 / 3.0));
        CHECK(s.within5mm == Approx(2.0 / 3.0));
    }
    SECTION("no samples") {
        const DistanceStatistics s = distanceStatistics(std::vector<double>{}, std::vector<double>{});
        CHECK(s.samples == 0);
        CHECK(s.area == 0.0);
    }
}

#pragma once
// Wall-clock timing for reports and benchmarks.

#include <chrono>

namespace likeness {

// Starts on construction; elapsedMs() reads without stopping.
class Stopwatch {
public:
    Stopwatch();
    void restart();
    double elapsedMs() const;

private:
    std::chrono::steady_clock::time_point start_;
};

}  // namespace likeness

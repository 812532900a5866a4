#include "core/stopwatch.h"

namespace likeness {

Stopwatch::Stopwatch() : start_(std::chrono::steady_clock::now()) {}

void Stopwatch::restart() { start_ = std::chrono::steady_clock::now(); }

double Stopwatch::elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace likeness

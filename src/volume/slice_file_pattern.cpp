#include "volume/slice_file_pattern.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"

namespace likeness::volume {
namespace {

struct Pattern {
    std::string prefix, suffix;
    int width = 0;
    bool zeroPad = false;
};

Pattern parsePattern(const std::string& pattern, const std::string& file) {
    Pattern p;
    int conversions = 0;
    std::string* out = &p.prefix;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            *out += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            *out += '%';
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        if (j < pattern.size() && pattern[j] == '0') {
            p.zeroPad = true;
            ++j;
        }
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) {
            if (p.width <= 32) p.width = p.width * 10 + (pattern[j] - '0');  // past 32 refused below
            ++j;
        }
        if (j >= pattern.size() || (pattern[j] != 'd' && pattern[j] != 'i') || p.width > 32)
            throwFileError(file, "data file pattern '" + pattern + "': only %d, %0<n>d or %<n>d is supported");
        ++conversions;
        out = &p.suffix;
        i = j;
    }
    if (conversions != 1) throwFileError(file, "data file pattern '" + pattern + "' must contain exactly one %d");
    return p;
}

}  // namespace

std::size_t sliceFileCount(long long min, long long max, long long step, const std::string& file) {
    if (step == 0 || (step > 0 && max < min) || (step < 0 && max > min))
        throwFileError(file, "data file numbers " + std::to_string(min) + " to " + std::to_string(max) + " by " +
                                 std::to_string(step) + " do not form a range");
    // |max - min| / |step| + 1 in unsigned arithmetic: exact for every pair of long longs.
    const auto lo = static_cast<unsigned long long>(std::min(min, max)),
               hi = static_cast<unsigned long long>(std::max(min, max));
    const unsigned long long span = hi - lo;
    const unsigned long long stride =
        step > 0 ? static_cast<unsigned long long>(step) : 0ull - static_cast<unsigned long long>(step);
    const unsigned long long steps = span / stride;  // count - 1: `count` itself may not fit in 64 bits
    const std::string count = steps == ~0ull ? "18446744073709551616" : std::to_string(steps + 1);
    if (steps >= kMaxSliceFiles)
        throwFileError(file, "data file numbers " + std::to_string(min) + " to " + std::to_string(max) + " by " +
                                 std::to_string(step) + " name " + count + " files, more than " +
                                 std::to_string(kMaxSliceFiles));
    return static_cast<std::size_t>(steps + 1);
}

std::vector<std::string> expandSliceFilePattern(const std::string& pattern, long long min, long long max,
                                                long long step, const std::string& file) {
    const Pattern p = parsePattern(pattern, file);
    const std::size_t count = sliceFileCount(min, max, step, file);
    std::vector<std::string> names;
    names.reserve(count);
    for (std::size_t q = 0; q < count; ++q) {
        // min + q step in wrapping unsigned arithmetic: no overflow even between extreme numbers.
        const auto u = static_cast<unsigned long long>(min) + q * static_cast<unsigned long long>(step);
        const auto n = static_cast<long long>(u);
        std::string digits = std::to_string(n < 0 ? 0ull - u : u);
        const std::size_t width = static_cast<std::size_t>(p.width) - (n < 0 ? 1 : 0);
        if (p.width > 0 && digits.size() < width) digits.insert(0, width - digits.size(), p.zeroPad ? '0' : ' ');
        if (n < 0) digits.insert(0, 1, '-');
        names.push_back(p.prefix + digits + p.suffix);
    }
    return names;
}

}  // namespace likeness::volume

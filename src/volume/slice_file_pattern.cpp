#include "volume/slice_file_pattern.h"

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
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])))
            p.width = p.width * 10 + (pattern[j++] - '0');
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

std::vector<std::string> expandSliceFilePattern(const std::string& pattern, long long min, long long max,
                                                long long step, const std::string& file) {
    const Pattern p = parsePattern(pattern, file);
    if (step == 0 || (step > 0 && max < min) || (step < 0 && max > min))
        throwFileError(file, "data file numbers " + std::to_string(min) + " to " + std::to_string(max) + " by " +
                                 std::to_string(step) + " do not form a range");
    std::vector<std::string> names;
    for (long long n = min; step > 0 ? n <= max : n >= max; n += step) {
        std::string digits = std::to_string(n < 0 ? -n : n);
        const std::size_t width = static_cast<std::size_t>(p.width) - (n < 0 ? 1 : 0);
        if (p.width > 0 && digits.size() < width) digits.insert(0, width - digits.size(), p.zeroPad ? '0' : ' ');
        if (n < 0) digits.insert(0, 1, '-');
        names.push_back(p.prefix + digits + p.suffix);
    }
    return names;
}

}  // namespace likeness::volume

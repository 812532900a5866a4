#include "cli/progress.h"

#include <cstdio>

#include <unistd.h>

#include "core/log.h"

namespace likeness::cli {

void printProgress(const char* command, int step, int steps, const char* what) {
    if (logLevel() == LogLevel::Quiet) return;
    if (!::isatty(2)) {
        std::fprintf(stderr, "%s: %d/%d %s\n", command, step, steps, what);
        return;
    }
    char bar[21];
    const int filled = 20 * step / steps;
    for (int k = 0; k < 20; ++k) bar[k] = k < filled ? '#' : '.';
    bar[20] = '\0';
    std::fprintf(stderr, "\r[%s] %d/%d %-40s", bar, step, steps, what);
    if (step == steps) std::fputc('\n', stderr);
    std::fflush(stderr);
}

}  // namespace likeness::cli

#include "fitting/fit_result.h"

#include <cstdio>

namespace likeness::fitting {

std::string formatFitReport(const FitResult& r) {
    std::string out;
    char buf[256];
    out += "step  level   DF   constraints  iterations  max before (mm)  max after (mm)  mean after (mm)  max angle (deg)  time (ms)\n";
    for (std::size_t s = 0; s < r.steps.size(); ++s) {
        const StepStatistics& st = r.steps[s];
        std::snprintf(buf, sizeof buf, "%4zu  %5d  %4.2f  %11d  %10d  %15.4f  %14.4f  %15.4f  %15.3f  %9.3f\n", s,
                      st.level, st.displacementFraction, st.constraints, st.iterations, st.maxBefore, st.maxAfter,
                      st.meanAfter, st.maxAngleAfterDeg, st.timeMs);
        out += buf;
    }
    std::snprintf(buf, sizeof buf,
                  "total: %zu constraints, %d iterations, max residual %.4f mm, mean %.4f mm, max normal angle %.3f deg, "
                  "%s, %.3f ms\n",
                  r.residuals.size(), r.iterations, r.maxResidual, r.meanResidual, r.maxNormalAngleDeg,
                  r.converged ? "converged" : "NOT converged", r.timeMs);
    out += buf;
    return out;
}

}  // namespace likeness::fitting

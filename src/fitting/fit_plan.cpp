#include "fitting/fit_plan.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"

namespace likeness::fitting {

bool FitPlan::bindsToLevel(int dataSet, int level) const {
    auto it = dataSetLevels.find(dataSet);
    if (it == dataSetLevels.end()) return true;
    return std::find(it->second.begin(), it->second.end(), level) != it->second.end();
}

void FitPlan::validate(int levelCount) const {
    if (steps.empty()) throw Error("fit plan: no steps");
    for (const FitStep& s : steps) {
        if (s.level < 0 || s.level >= levelCount)
            throw Error("fit plan: step at level " + std::to_string(s.level) + " but the surface has levels 0.." +
                        std::to_string(levelCount - 1));
        if (!(s.displacementFraction > 0.0 && s.displacementFraction <= 1.0))
            throw Error("fit plan: displacement fraction " + std::to_string(s.displacementFraction) +
                        " at level " + std::to_string(s.level) + " is outside (0, 1]");
    }
}

std::string FitPlan::describe() const {
    std::string out;
    char buf[48];
    for (const FitStep& s : steps) {
        std::snprintf(buf, sizeof buf, "%sL%d:%.2f", out.empty() ? "" : " ", s.level, s.displacementFraction);
        out += buf;
    }
    return out;
}

FitPlan FitPlan::uniform(int levels, double df) {
    FitPlan p;
    for (int l = 0; l < levels; ++l) p.steps.push_back({l, l + 1 == levels ? 1.0 : df});
    return p;
}

}  // namespace likeness::fitting

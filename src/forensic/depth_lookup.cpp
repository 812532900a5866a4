#include "forensic/depth_lookup.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/error.h"

namespace likeness::forensic {
namespace {

// Builds in the order a fill tries them, per build of the chosen table.
std::vector<std::string> buildOrder(const std::string& build) {
    if (build == "normal") return {"obese", "emaciated"};
    if (build == "emaciated") return {"normal", "obese"};
    if (build == "obese") return {"normal", "emaciated"};
    return {};
}

// Mid-age of "a-b" or "a+" (taken as a decade: a..a+10); nullopt for "adult" and other labels.
std::optional<double> midAge(const std::string& group) {
    int lo = 0;
    const char* begin = group.data();
    const char* end = group.data() + group.size();
    auto [p, ec] = std::from_chars(begin, end, lo);
    if (ec != std::errc() || p == begin) return std::nullopt;
    if (p + 1 == end && *p == '+') return lo + 5.0;
    if (p == end || *p != '-') return std::nullopt;
    int hi = 0;
    auto [q, ec2] = std::from_chars(p + 1, end, hi);
    if (ec2 != std::errc() || q != end || hi < lo) return std::nullopt;
    return 0.5 * (lo + hi);
}

// The mean's reason from a '|'-separated missing_reason, cut to its first clause (the table keeps
// the whole text, with the raw OCR and candidates).
std::string meanReason(const DepthCell& cell) {
    std::string_view all = cell.missingReason;
    while (!all.empty()) {
        const std::size_t bar = all.find(" | ");
        std::string_view part = all.substr(0, bar);
        if (part.substr(0, 4) == "mean") return std::string(part.substr(0, std::min(part.find("; "), part.find(" ["))));
        if (bar == std::string_view::npos) break;
        all.remove_prefix(bar + 3);
    }
    return cell.missingReason.empty() ? "mean: empty" : cell.missingReason;
}

}  // namespace

std::string_view fillPolicyName(FillPolicy policy) {
    switch (policy) {
        case FillPolicy::None:
            return "none";
        case FillPolicy::NearestBuild:
            return "nearest-build";
        case FillPolicy::NearestAgeGroup:
            return "nearest-age-group";
    }
    return "none";
}

FillPolicy parseFillPolicy(std::string_view name) {
    for (FillPolicy p : {FillPolicy::None, FillPolicy::NearestBuild, FillPolicy::NearestAgeGroup})
        if (fillPolicyName(p) == name) return p;
    throw Error("unknown fill policy '" + std::string(name) + "' (expected none, nearest-build or nearest-age-group)");
}

std::vector<const TissueDepthTable*> fillCandidates(const TissueDepthLibrary& library, const TissueDepthTable& table,
                                                    FillPolicy policy) {
    std::vector<const TissueDepthTable*> out;
    auto related = [&](const TissueDepthTable& t) {
        return &t != &table && t.set() == table.set() && t.populationId() == table.populationId() &&
               t.sex() == table.sex();
    };
    if (policy == FillPolicy::NearestBuild) {
        for (const std::string& build : buildOrder(table.build()))
            for (const TissueDepthTable& t : library.tables())
                if (related(t) && t.build() == build && t.ageGroup() == table.ageGroup()) out.push_back(&t);
    } else if (policy == FillPolicy::NearestAgeGroup) {
        const std::optional<double> mid = midAge(table.group());
        if (!mid) return out;
        std::vector<std::pair<std::pair<double, double>, const TissueDepthTable*>> ranked;
        for (const TissueDepthTable& t : library.tables()) {
            const std::optional<double> m = midAge(t.group());
            if (related(t) && m && t.build() == table.build()) ranked.push_back({{std::abs(*m - *mid), *m}, &t});
        }
        std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (const auto& r : ranked) out.push_back(r.second);
    }
    return out;
}

DepthLookup lookupDepths(const TissueDepthLibrary& library, std::string_view tableId,
                         const std::vector<std::string>& landmarks, const DepthLookupOptions& options) {
    const TissueDepthTable& table = library.resolve(tableId);
    const std::vector<const TissueDepthTable*> candidates = fillCandidates(library, table, options.fill);
    DepthLookup result;
    result.tableId = table.id();
    result.fill = options.fill;
    std::vector<std::string> missing;
    for (const std::string& name : landmarks) {
        std::string row = name;
        if (!table.cell(name) && options.catalogue)
            if (const Landmark* l = options.catalogue->find(name)) row = l->tableLandmark;
        const DepthCell* cell = table.cell(row);
        if (cell && cell->meanMm) {
            result.depths.push_back({name, row, *cell->meanMm, cell->n, table.id()});
            continue;
        }
        const std::string reason = cell ? meanReason(*cell) : "not a landmark of this table";
        const TissueDepthTable* from = nullptr;
        for (const TissueDepthTable* t : candidates)
            if (t->depth(row)) {
                from = t;
                break;
            }
        if (!from) {
            missing.push_back(name + (row != name ? " (row " + row + ")" : "") + " (" + reason + ")");
            continue;
        }
        const DepthCell& filled = *from->cell(row);
        result.depths.push_back({name, row, *filled.meanMm, filled.n, from->id()});
        result.fills.push_back({name, from->id(), *filled.meanMm, reason});
    }
    if (!missing.empty()) {
        std::string list;
        for (const std::string& m : missing) list += (list.empty() ? "" : "; ") + m;
        throw Error(
            table.id() + ": no depth for " + std::to_string(missing.size()) + " of " +
            std::to_string(landmarks.size()) + " landmarks: " + list +
            (options.fill == FillPolicy::None
                 ? " (choose a fill policy, nearest-build or nearest-age-group, or give the depths by hand)"
                 : " (fill policy " + std::string(fillPolicyName(options.fill)) + " found no related table with it)"));
    }
    return result;
}

}  // namespace likeness::forensic

// `likeness tables`: the tissue-depth tables and landmark catalogues a case can use (seed 001,
// Appendices B–D): every table id with its N and landmark count; one table's depths, N and
// missing cells with their reasons; the catalogues' landmarks; and a depth lookup with a fill policy.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "core/error.h"
#include "forensic/assets_directory.h"
#include "forensic/depth_lookup.h"
#include "forensic/landmark_catalogue.h"
#include "forensic/tissue_depth_library.h"

namespace likeness::cli {
namespace {

struct TablesOptions {
    std::string id;
    std::string source;
    bool landmarks = false;
    std::vector<std::string> csv;
    std::string assets;
    std::vector<std::string> lookup;
    std::string catalogue;
    std::string fill = "none";
};

std::string number(const std::optional<double>& v) {
    if (!v) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", *v);
    return buf;
}

std::string count(const std::optional<int>& n) {
    return n ? std::to_string(*n) : "-";
}

std::vector<std::string> splitList(const std::vector<std::string>& items) {
    std::vector<std::string> out;
    for (const std::string& item : items) {
        std::stringstream s(item);
        for (std::string part; std::getline(s, part, ',');)
            if (!part.empty()) out.push_back(part);
    }
    return out;
}

void listTables(const forensic::TissueDepthLibrary& library, const TablesOptions& o, const std::string& dir) {
    std::size_t width = 2, shown = 0;
    bool inferred = false;
    for (const auto& t : library.tables())
        if (o.source.empty() || t.set() == o.source) width = std::max(width, t.id().size() + 1);
    for (const auto& t : library.tables()) shown += o.source.empty() || t.set() == o.source;
    std::printf("%zu tissue-depth tables (%s; depths = landmarks with a mean depth / landmarks)\n", shown, dir.c_str());
    std::printf("%-*s %4s %7s  %s\n", static_cast<int>(width), "id", "N", "depths", "source");
    for (const auto& t : library.tables()) {
        if (!o.source.empty() && t.set() != o.source) continue;
        const bool mark = !t.transcribedId().empty();
        inferred |= mark;
        const std::string depths = std::to_string(t.depthCount()) + "/" + std::to_string(t.cells().size());
        std::printf("%-*s %4s %7s  %s\n", static_cast<int>(width), (t.id() + (mark ? "*" : "")).c_str(),
                    count(t.n()).c_str(), depths.c_str(), t.source().c_str());
    }
    if (inferred)
        std::printf(
            "* age group inferred from the design of the study: the seed's label is unreadable; the id with the "
            "transcribed label (e.g. helmer:white-european:male:unlabelled_2) is accepted too\n");
}

void showTable(const forensic::TissueDepthTable& t) {
    std::printf("table   %s\n", t.id().c_str());
    std::printf("source  %s (%s, %s%s%s)\n", t.source().c_str(), t.population().c_str(), t.sex().c_str(),
                t.build().empty() ? "" : (", " + t.build()).c_str(),
                t.ageGroup().empty() ? "" : (", " + t.ageGroup()).c_str());
    if (!t.transcribedId().empty())
        std::printf("group   %s inferred; the seed's label is unreadable (transcribed as %s)\n", t.group().c_str(),
                    t.ageGroup().c_str());
    std::printf("file    %s\n", t.file().c_str());
    std::printf("N       %s; %zu of %zu landmarks have a depth\n", count(t.n()).c_str(), t.depthCount(),
                t.cells().size());
    std::size_t width = 8;
    for (const auto& c : t.cells()) width = std::max(width, c.landmark.size());
    std::printf("%3s  %-*s %8s %6s %12s %4s\n", "no", static_cast<int>(width), "landmark", "mean_mm", "sd_mm",
                "range_mm", "n");
    for (const auto& c : t.cells()) {
        const std::string range = c.minMm || c.maxMm ? number(c.minMm) + "-" + number(c.maxMm) : "-";
        std::printf("%3s  %-*s %8s %6s %12s %4s%s\n", count(c.number).c_str(), static_cast<int>(width),
                    c.landmark.c_str(), number(c.meanMm).c_str(), number(c.sdMm).c_str(), range.c_str(),
                    count(c.n).c_str(), c.meanMm ? (c.note.empty() ? "" : "  (note)") : "  missing");
    }
    std::size_t missing = t.cells().size() - t.depthCount();
    if (missing) {
        std::printf("missing depths (%zu):\n", missing);
        for (const auto& c : t.cells())
            if (!c.meanMm) std::printf("  %s: %s\n", c.landmark.c_str(), c.missingReason.c_str());
    }
    std::size_t notes = 0;
    for (const auto& c : t.cells()) notes += !c.note.empty() || (c.meanMm && !c.missingReason.empty());
    if (notes) {
        std::printf("notes (%zu):\n", notes);
        for (const auto& c : t.cells()) {
            std::string text = c.note;
            if (c.meanMm && !c.missingReason.empty()) text += (text.empty() ? "" : " | ") + c.missingReason;
            if (!text.empty()) std::printf("  %s: %s\n", c.landmark.c_str(), text.c_str());
        }
    }
}

void listLandmarks(const forensic::LandmarkCatalogue& c) {
    std::printf("%s: %s; %zu entries, %zu points (%s)\n", c.name().c_str(), c.title().c_str(), c.landmarks().size(),
                c.pointCount(), c.source().c_str());
    std::size_t width = 4;
    for (const auto& l : c.landmarks()) width = std::max(width, l.name.size());
    std::printf("%3s  %-*s %-8s %s\n", "no", static_cast<int>(width), "name", "side", "table row");
    for (const auto& l : c.landmarks()) {
        std::printf("%3d  %-*s %-8s %s\n", l.number, static_cast<int>(width), l.name.c_str(),
                    std::string(forensic::sideName(l.side)).c_str(), l.tableLandmark.c_str());
        std::printf("     %s\n", l.description.c_str());
    }
}

void showLookup(const forensic::DepthLookup& r) {
    std::printf("depths from %s (fill policy: %s)\n", r.tableId.c_str(),
                std::string(forensic::fillPolicyName(r.fill)).c_str());
    for (const auto& d : r.depths)
        std::printf("  %-24s %6g mm  n %-3s %s\n", d.landmark.c_str(), d.depthMm, count(d.n).c_str(),
                    d.tableId == r.tableId ? "" : ("filled from " + d.tableId).c_str());
    std::printf("fills: %zu\n", r.fills.size());
    for (const auto& f : r.fills)
        std::printf("  %s: %g mm from %s (%s)\n", f.landmark.c_str(), f.depthMm, f.fromTableId.c_str(),
                    f.reason.c_str());
}

int runTables(const TablesOptions& o) {
    const std::string assets = o.assets.empty() ? forensic::assetsDirectory() : o.assets;
    const std::string dir = assets + "/tissue-depth";
    forensic::TissueDepthLibrary library = forensic::TissueDepthLibrary::loadDirectory(dir);
    for (const std::string& f : o.csv) library.addFile(f);
    if (!o.source.empty()) {
        std::set<std::string> sets;
        for (const auto& t : library.tables()) sets.insert(t.set());
        if (!sets.count(o.source)) {
            std::string known;
            for (const std::string& s : sets) known += (known.empty() ? "" : ", ") + s;
            throw Error("--source: no tables of set '" + o.source + "' (loaded sets: " + known + ")");
        }
    }
    if (!o.lookup.empty() && o.id.empty()) throw Error("--lookup needs --id, the table to look the depths up in");

    if (o.landmarks) {
        const std::vector<std::string> names =
            o.source.empty() ? forensic::landmarkCatalogueNames(assets) : std::vector<std::string>{o.source};
        for (const std::string& n : names) listLandmarks(forensic::loadLandmarkCatalogue(assets, n));
        if (o.id.empty()) return 0;
    }
    if (o.id.empty()) {
        listTables(library, o, dir);
        return 0;
    }
    const forensic::TissueDepthTable& table = library.resolve(o.id);
    if (o.lookup.empty()) {
        showTable(table);
        return 0;
    }
    forensic::DepthLookupOptions lookup;
    lookup.fill = forensic::parseFillPolicy(o.fill);
    std::optional<forensic::LandmarkCatalogue> catalogue;
    const std::string catalogueName = o.catalogue.empty() ? table.set() : o.catalogue;
    if (!o.catalogue.empty() || std::filesystem::exists(assets + "/landmarks/" + catalogueName + ".json")) {
        catalogue = forensic::loadLandmarkCatalogue(assets, catalogueName);
        lookup.catalogue = &*catalogue;
    }
    std::vector<std::string> names = splitList(o.lookup);
    if (names == std::vector<std::string>{"all"}) {
        if (!catalogue) throw Error("--lookup all needs a landmark catalogue (--catalogue)");
        names.clear();
        for (const auto& l : catalogue->landmarks()) names.push_back(l.name);
    }
    showLookup(forensic::lookupDepths(library, table.id(), names, lookup));
    return 0;
}

}  // namespace

void addTablesCommand(CLI::App& app, Runner& run) {
    auto o = std::make_shared<TablesOptions>();
    CLI::App* cmd = app.add_subcommand("tables", "List tissue-depth tables and landmark catalogues; look up depths");
    cmd->add_option("--id", o->id, "Show one table, e.g. rhine:american-caucasian:male:obese");
    cmd->add_option("--source", o->source, "Only this source: rhine, manhein, helmer (or a user set)");
    cmd->add_flag("--landmarks", o->landmarks, "List the landmark catalogues (of --source) with placement guides");
    cmd->add_option("--csv", o->csv, "Also load this depth CSV (same columns as assets/tissue-depth; repeatable)");
    cmd->add_option("--assets", o->assets,
                    "Assets directory (default: $LIKENESS_ASSETS, the source tree, <exe>/../share)");
    cmd->add_option("--lookup", o->lookup, "Look up these landmarks (comma-separated, or 'all') in the --id table");
    cmd->add_option("--catalogue", o->catalogue, "Catalogue the --lookup names come from (default: the table's set)");
    cmd->add_option("--fill", o->fill, "Fill policy for missing depths: none, nearest-build, nearest-age-group")
        ->capture_default_str();
    cmd->callback([o, &run] { run = [o] { return runTables(*o); }; });
}

}  // namespace likeness::cli

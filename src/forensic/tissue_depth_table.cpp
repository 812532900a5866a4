#include "forensic/tissue_depth_table.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"

namespace likeness::forensic {
namespace {

// Column order of the files in assets/tissue-depth/: the reference transcription's columns, then ours.
constexpr std::array<const char*, 18> kColumns = {
    "source", "population", "sex", "build", "age_group",     "landmark_no", "landmark_name", "mean_mm",        "sd_mm",
    "min_mm", "max_mm",     "n",   "set",   "population_id", "group",       "landmark",      "missing_reason", "note"};
constexpr std::array<const char*, 6> kRequired = {"set", "population_id", "sex", "group", "landmark", "mean_mm"};

// Splits one CSV record (RFC 4180 quoting; no line breaks inside quotes).
std::vector<std::string> splitCsv(const std::string& line, const std::string& where) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                fields.back() += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                fields.back() += c;
            }
        } else if (c == '"') {
            if (!fields.back().empty()) throw Error(where + ": stray '\"' inside an unquoted field");
            quoted = true;
        } else if (c == ',') {
            fields.emplace_back();
        } else {
            fields.back() += c;
        }
    }
    if (quoted) throw Error(where + ": unterminated quoted field");
    return fields;
}

std::optional<double> number(const std::string& text, const char* column, const std::string& where) {
    if (text.empty()) return std::nullopt;
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        throw Error(where + ": " + column + " '" + text + "' is not a number");
    if (v < 0) throw Error(where + ": " + column + " " + text + " is negative");
    return v;
}

std::optional<int> integer(const std::string& text, const char* column, const std::string& where) {
    if (text.empty()) return std::nullopt;
    int v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v <= 0)
        throw Error(where + ": " + column + " '" + text + "' is not a positive integer");
    return v;
}

// Id parts and landmark keys: lower-case ASCII, digits, '-', '+', '_' and '.'; no ':' (the id separator).
void requireKey(const std::string& value, const char* column, const std::string& where) {
    const bool ok = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '_' || c == '.';
    });
    if (!ok)
        throw Error(where + ": " + column + " '" + value +
                    "' must be lower-case letters, digits, '-', '+', '_' or '.'");
}

}  // namespace

std::string TissueDepthTable::transcribedId() const {
    if (ageGroup_.empty() || ageGroup_ == group_ || ageGroup_ == "adult") return {};
    return set_ + ":" + populationId_ + ":" + sex_ + ":" + ageGroup_;
}

const DepthCell* TissueDepthTable::cell(std::string_view landmark) const {
    for (const DepthCell& c : cells_)
        if (c.landmark == landmark) return &c;
    return nullptr;
}

std::optional<double> TissueDepthTable::depth(std::string_view landmark) const {
    const DepthCell* c = cell(landmark);
    return c ? c->meanMm : std::nullopt;
}

std::optional<int> TissueDepthTable::n() const {
    std::optional<int> best;
    for (const DepthCell& c : cells_)
        if (c.n && (!best || *c.n > *best)) best = c.n;
    return best;
}

std::size_t TissueDepthTable::depthCount() const {
    return static_cast<std::size_t>(
        std::count_if(cells_.begin(), cells_.end(), [](const DepthCell& c) { return c.meanMm.has_value(); }));
}

std::vector<TissueDepthTable> readTissueDepthCsv(const std::string& path) {
    const std::string text = readFile(path);
    std::vector<std::string> lines;
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(std::move(line));
        start = end + 1;
    }
    if (lines.empty() || lines.front().empty())
        throwFileError(path, "line 1: expected a header row, the file is empty");

    // Header: every column known, none twice, the required ones present.
    const std::vector<std::string> header = splitCsv(lines.front(), path + ": line 1");
    std::map<std::string, std::size_t> column;
    for (std::size_t i = 0; i < header.size(); ++i) {
        const std::string where = path + ": line 1";
        if (std::find_if(kColumns.begin(), kColumns.end(), [&](const char* k) { return header[i] == k; }) ==
            kColumns.end())
            throw Error(where + ": unknown column '" + header[i] + "' (expected the columns of the depth CSV format)");
        if (!column.emplace(header[i], i).second) throw Error(where + ": column '" + header[i] + "' appears twice");
    }
    for (const char* required : kRequired)
        if (!column.count(required)) throwFileError(path, std::string("line 1: missing column '") + required + "'");

    std::vector<TissueDepthTable> tables;
    std::map<std::string, std::size_t> byId;
    for (std::size_t li = 1; li < lines.size(); ++li) {
        if (lines[li].empty()) continue;
        const std::string where = path + ": line " + std::to_string(li + 1);
        const std::vector<std::string> f = splitCsv(lines[li], where);
        if (f.size() != header.size())
            throw Error(where + ": " + std::to_string(f.size()) + " fields, expected " + std::to_string(header.size()));
        auto get = [&](const char* name) -> std::string {
            auto it = column.find(name);
            return it == column.end() ? std::string() : f[it->second];
        };
        const std::string set = get("set"), population = get("population_id"), sex = get("sex"), group = get("group");
        requireKey(set, "set", where);
        requireKey(population, "population_id", where);
        requireKey(group, "group", where);
        if (sex != "female" && sex != "male") throw Error(where + ": sex '" + sex + "' is not female or male");
        const std::string build = get("build");
        if (!build.empty() && build != "emaciated" && build != "normal" && build != "obese")
            throw Error(where + ": build '" + build + "' is not emaciated, normal, obese or empty");
        const std::string id = set + ":" + population + ":" + sex + ":" + group;

        auto [it, fresh] = byId.emplace(id, tables.size());
        if (fresh) {
            TissueDepthTable t;
            t.id_ = id;
            t.set_ = set;
            t.populationId_ = population;
            t.sex_ = sex;
            t.group_ = group;
            t.build_ = build;
            t.ageGroup_ = get("age_group");
            t.population_ = get("population");
            t.source_ = get("source");
            t.file_ = path;
            tables.push_back(std::move(t));
        }
        TissueDepthTable& t = tables[it->second];
        if (t.build_ != build || t.ageGroup_ != get("age_group") || t.population_ != get("population") ||
            t.source_ != get("source"))
            throw Error(where + ": build, age_group, population and source must be the same on every row of table " +
                        id);

        DepthCell c;
        c.landmark = get("landmark");
        requireKey(c.landmark, "landmark", where);
        if (t.cell(c.landmark)) throw Error(where + ": landmark '" + c.landmark + "' appears twice in table " + id);
        c.number = integer(get("landmark_no"), "landmark_no", where);
        c.printedName = get("landmark_name");
        c.meanMm = number(get("mean_mm"), "mean_mm", where);
        c.sdMm = number(get("sd_mm"), "sd_mm", where);
        c.minMm = number(get("min_mm"), "min_mm", where);
        c.maxMm = number(get("max_mm"), "max_mm", where);
        c.n = integer(get("n"), "n", where);
        c.missingReason = get("missing_reason");
        c.note = get("note");
        if (!c.meanMm && c.missingReason.empty()) c.missingReason = "mean: empty in " + path;
        t.cells_.push_back(std::move(c));
    }
    if (tables.empty()) throwFileError(path, "no table rows after the header");
    return tables;
}

}  // namespace likeness::forensic

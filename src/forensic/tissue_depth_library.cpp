#include "forensic/tissue_depth_library.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.h"

namespace likeness::forensic {
namespace {

// Levenshtein distance, O(|a| |b|); ids are short.
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

}  // namespace

TissueDepthLibrary TissueDepthLibrary::loadDirectory(const std::string& directory) {
    std::error_code ec;
    if (!std::filesystem::is_directory(directory, ec))
        throwFileError(directory, "not a directory of tissue-depth CSVs");
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(directory, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".csv") files.push_back(entry.path().string());
    if (files.empty()) throwFileError(directory, "no *.csv tissue-depth tables in this directory");
    std::sort(files.begin(), files.end());
    TissueDepthLibrary library;
    for (const std::string& f : files) library.addFile(f);
    return library;
}

void TissueDepthLibrary::addFile(const std::string& path) {
    std::vector<TissueDepthTable> loaded = readTissueDepthCsv(path);
    for (const TissueDepthTable& t : loaded)
        if (const TissueDepthTable* old = find(t.id()))
            throwFileError(path, "table id '" + t.id() + "' is already loaded from " + old->file());
    for (TissueDepthTable& t : loaded) tables_.push_back(std::move(t));
}

std::vector<std::string> TissueDepthLibrary::ids() const {
    std::vector<std::string> ids;
    for (const TissueDepthTable& t : tables_) ids.push_back(t.id());
    return ids;
}

const TissueDepthTable* TissueDepthLibrary::find(std::string_view id) const {
    for (const TissueDepthTable& t : tables_)
        if (t.id() == id) return &t;
    for (const TissueDepthTable& t : tables_)
        if (t.transcribedId() == id) return &t;
    return nullptr;
}

const TissueDepthTable& TissueDepthLibrary::resolve(std::string_view id) const {
    if (const TissueDepthTable* t = find(id)) return *t;
    std::vector<std::pair<std::size_t, std::string>> ranked;
    for (const TissueDepthTable& t : tables_) ranked.emplace_back(editDistance(id, t.id()), t.id());
    std::sort(ranked.begin(), ranked.end());
    std::string closest;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, ranked.size()); ++i)
        closest += (i ? ", " : "") + ranked[i].second;
    throw Error("unknown table id '" + std::string(id) + "'; closest: " + closest + " (" +
                std::to_string(tables_.size()) +
                " tables; ids are set:population:sex:build-or-age-group, `likeness tables` lists them)");
}

std::string tableIdWithGroup(const std::string& id, const std::string& group) {
    const auto colon = id.rfind(':');
    if (colon == std::string::npos) throw Error("table id '" + id + "' has no group to replace with '" + group + "'");
    return id.substr(0, colon + 1) + group;
}

std::string tableLabel(const std::string& id) {
    std::string s = id.substr(id.rfind(':') + 1);
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '-';
    return s;
}

}  // namespace likeness::forensic

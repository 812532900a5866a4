#include "forensic/landmark_catalogue.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/json_file.h"

namespace likeness::forensic {
namespace {

constexpr const char* kFormat = "likeness-landmarks/1";

std::string stringField(const Json& doc, const std::string& key, const std::string& context) {
    const Json& v = requireField(doc, key, context);
    if (!v.is_string() || v.get<std::string>().empty())
        throw Error(context + ": '" + key + "' must be a non-empty string");
    return v.get<std::string>();
}

// Keys are lower-case ASCII words joined by '-' so they can be typed on a command line and in dowel files.
bool validKey(const std::string& s) {
    if (s.empty() || s.front() == '-' || s.back() == '-') return false;
    return std::all_of(s.begin(), s.end(),
                       [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
}

bool endsWith(const std::string& s, std::string_view suffix) {
    return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string_view sideName(Side side) {
    switch (side) {
        case Side::Midline:
            return "midline";
        case Side::Left:
            return "left";
        case Side::Right:
            return "right";
    }
    return "midline";
}

LandmarkCatalogue LandmarkCatalogue::load(const std::string& path) {
    const Json doc = readJsonFile(path);
    requireFormat(doc, kFormat, path);
    LandmarkCatalogue c;
    c.file_ = path;
    c.name_ = stringField(doc, "catalogue", path);
    if (!validKey(c.name_))
        throw Error(path + ": catalogue: '" + c.name_ + "' must be lower-case letters, digits and '-'");
    c.title_ = stringField(doc, "title", path);
    c.source_ = stringField(doc, "source", path);
    c.tableSet_ = stringField(doc, "table_set", path);
    const Json& list = requireField(doc, "landmarks", path);
    if (!list.is_array() || list.empty()) throw Error(path + ": 'landmarks' must be a non-empty array");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string at = path + ": landmarks[" + std::to_string(i) + "]";
        const Json& e = list[i];
        if (!e.is_object()) throw Error(at + ": expected an object");
        Landmark l;
        l.name = stringField(e, "name", at);
        const std::string named = at + " (" + l.name + ")";
        if (!validKey(l.name)) throw Error(named + ".name: must be lower-case letters, digits and '-'");
        if (!seen.insert(l.name).second) throw Error(named + ".name: duplicate name");
        const Json& number = requireField(e, "number", named);
        if (!number.is_number_integer() || number.get<int>() <= 0)
            throw Error(named + ".number: expected a positive integer");
        l.number = number.get<int>();
        const std::string side = stringField(e, "side", named);
        if (side == "midline")
            l.side = Side::Midline;
        else if (side == "left")
            l.side = Side::Left;
        else if (side == "right")
            l.side = Side::Right;
        else
            throw Error(named + ".side: '" + side + "' is not midline, left or right");
        const bool suffixL = endsWith(l.name, "-l"), suffixR = endsWith(l.name, "-r");
        if ((l.side == Side::Left) != suffixL || (l.side == Side::Right) != suffixR)
            throw Error(named + ".side: left entries end in -l, right entries in -r, midline entries in neither");
        l.description = stringField(e, "description", named);
        l.tableLandmark = stringField(e, "table_landmark", named);
        if (!validKey(l.tableLandmark))
            throw Error(named + ".table_landmark: must be lower-case letters, digits and '-'");
        c.landmarks_.push_back(std::move(l));
    }
    return c;
}

std::size_t LandmarkCatalogue::pointCount() const {
    std::set<int> numbers;
    for (const Landmark& l : landmarks_) numbers.insert(l.number);
    return numbers.size();
}

const Landmark* LandmarkCatalogue::find(std::string_view name) const {
    for (const Landmark& l : landmarks_)
        if (l.name == name) return &l;
    return nullptr;
}

const Landmark& LandmarkCatalogue::at(std::string_view name) const {
    if (const Landmark* l = find(name)) return *l;
    throw Error(file_ + ": catalogue '" + name_ + "' has no landmark '" + std::string(name) + "'");
}

LandmarkCatalogue loadLandmarkCatalogue(const std::string& assets, const std::string& name) {
    const std::filesystem::path path = std::filesystem::path(assets) / "landmarks" / (name + ".json");
    if (!std::filesystem::exists(path)) {
        std::string known;
        for (const std::string& n : landmarkCatalogueNames(assets)) known += (known.empty() ? "" : ", ") + n;
        throw Error("unknown landmark catalogue '" + name + "' (" + assets + "/landmarks has: " + known + ")");
    }
    return LandmarkCatalogue::load(path.string());
}

std::vector<std::string> landmarkCatalogueNames(const std::string& assets) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(assets) / "landmarks", ec))
        if (entry.is_regular_file() && entry.path().extension() == ".json")
            names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace likeness::forensic

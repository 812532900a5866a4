#include "growth/growth_atlas.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "core/json_file.h"

namespace likeness::growth {
namespace {

constexpr const char* kFormat = "likeness-growth-atlas/1";

std::string stringField(const Json& e, const std::string& key, const std::string& context) {
    const Json& v = requireField(e, key, context);
    if (!v.is_string()) throw Error(context + ": '" + key + "' must be a string");
    return v.get<std::string>();
}

template <class T>
std::vector<T> numbers(const Json& e, const std::string& key, const std::string& context) {
    const Json& list = requireField(e, key, context);
    if (!list.is_array()) throw Error(context + ": '" + key + "' must be an array of numbers");
    std::vector<T> out;
    for (const Json& x : list) {
        if (!x.is_number() || !std::isfinite(x.get<double>()))
            throw Error(context + ": '" + key + "' must hold finite numbers");
        out.push_back(x.get<T>());
    }
    return out;
}

AtlasSeries readSeries(const Json& e, const std::string& context) {
    if (!e.is_object()) throw Error(context + ": expected an object {age, mean, sd, n}");
    AtlasSeries s;
    s.ages = numbers<double>(e, "age", context);
    s.means = numbers<double>(e, "mean", context);
    s.sds = numbers<double>(e, "sd", context);
    s.counts = numbers<int>(e, "n", context);
    if (s.ages.empty()) throw Error(context + ": no ages");
    if (s.means.size() != s.ages.size() || s.sds.size() != s.ages.size() || s.counts.size() != s.ages.size())
        throw Error(context + ": 'age', 'mean', 'sd' and 'n' must have the same length");
    for (std::size_t i = 1; i < s.ages.size(); ++i)
        if (!(s.ages[i] > s.ages[i - 1])) throw Error(context + ": ages must be strictly ascending");
    for (double m : s.means)
        if (!(m > 0.0)) throw Error(context + ": means must be positive");
    return s;
}

std::vector<AtlasMeasure> readMeasures(const Json& doc, const std::string& key, std::size_t points,
                                       const GrowthAtlas& atlas, const std::string& path) {
    const Json& list = requireField(doc, key, path);
    if (!list.is_array()) throw Error(path + ": '" + key + "' must be an array");
    std::vector<AtlasMeasure> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
        std::string where = path + ": " + key + " " + std::to_string(i);
        if (!list[i].is_object()) throw Error(where + ": expected an object");
        AtlasMeasure m;
        m.code = stringField(list[i], "code", where);
        where += " ('" + m.code + "')";
        if (list[i].contains("name")) m.name = stringField(list[i], "name", where);
        const Json& codes = requireField(list[i], "landmarks", where);
        if (!codes.is_array() || codes.size() != points)
            throw Error(where + ": 'landmarks' must list " + std::to_string(points) + " landmark codes");
        for (const Json& c : codes) {
            if (!c.is_string() || !atlas.landmark(c.get<std::string>()))
                throw Error(where + ": unknown landmark code " + c.dump());
            m.landmarks.push_back(c.get<std::string>());
        }
        m.male = readSeries(requireField(list[i], "male", where), where + " male");
        m.female = readSeries(requireField(list[i], "female", where), where + " female");
        out.push_back(std::move(m));
    }
    return out;
}

}  // namespace

const AtlasLandmark* GrowthAtlas::landmark(const std::string& code) const {
    for (const AtlasLandmark& l : landmarks)
        if (l.code == code) return &l;
    return nullptr;
}

GrowthAtlas readGrowthAtlas(const std::string& path) {
    const Json doc = readJsonFile(path);
    requireFormat(doc, kFormat, path);
    GrowthAtlas atlas;
    atlas.id = stringField(doc, "id", path);
    if (doc.contains("title")) atlas.title = stringField(doc, "title", path);
    atlas.citation = stringField(doc, "citation", path);
    const Json& landmarks = requireField(doc, "landmarks", path);
    if (!landmarks.is_array() || landmarks.empty()) throw Error(path + ": 'landmarks' must be a non-empty array");
    std::set<std::string> codes;
    for (std::size_t i = 0; i < landmarks.size(); ++i) {
        const std::string where = path + ": landmark " + std::to_string(i);
        if (!landmarks[i].is_object()) throw Error(where + ": expected an object");
        AtlasLandmark l;
        l.code = stringField(landmarks[i], "code", where);
        l.name = stringField(landmarks[i], "name", where);
        if (landmarks[i].contains("bilateral")) {
            if (!landmarks[i]["bilateral"].is_boolean()) throw Error(where + ": 'bilateral' must be true or false");
            l.bilateral = landmarks[i]["bilateral"].get<bool>();
        }
        if (landmarks[i].contains("description")) l.description = stringField(landmarks[i], "description", where);
        if (!codes.insert(l.code).second) throw Error(where + ": duplicate code '" + l.code + "'");
        atlas.landmarks.push_back(std::move(l));
    }
    atlas.distances = readMeasures(doc, "linear", 2, atlas, path);
    atlas.angles = readMeasures(doc, "angular", 3, atlas, path);
    return atlas;
}

double atlasMean(const AtlasMeasure& measure, Sex sex, double age) {
    const AtlasSeries& s = measure.series(sex);
    const double lo = s.ages.front(), hi = s.ages.back();
    if (!(age >= lo - 1e-9 && age <= hi + 1e-9))
        throw Error("atlas measure " + measure.code + " (" + sexName(sex) + ") covers ages " + std::to_string(lo) +
                    " to " + std::to_string(hi) + " years, not " + std::to_string(age));
    const auto it = std::lower_bound(s.ages.begin(), s.ages.end(), age - 1e-9);
    const std::size_t k = static_cast<std::size_t>(it - s.ages.begin());
    if (k == 0) return s.means.front();
    if (k >= s.ages.size()) return s.means.back();
    const double t = std::clamp((age - s.ages[k - 1]) / (s.ages[k] - s.ages[k - 1]), 0.0, 1.0);
    return s.means[k - 1] + t * (s.means[k] - s.means[k - 1]);
}

std::string sexName(Sex sex) {
    return sex == Sex::Male ? "male" : "female";
}

Sex parseSex(const std::string& name, const std::string& context) {
    if (name == "male") return Sex::Male;
    if (name == "female") return Sex::Female;
    throw Error(context + ": sex must be \"male\" or \"female\" (got \"" + name + "\")");
}

}  // namespace likeness::growth

#include "core/json_file.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"

namespace likeness {

Json readJsonFile(const std::string& path) {
    const std::string text = readFile(path);
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& e) {
        throwFileError(path, std::string("not valid JSON: ") + e.what());
    } catch (const Json::exception& e) {  // e.g. a number out of range (1e999)
        throwFileError(path, std::string("not valid JSON: ") + e.what());
    }
}

double finiteNumber(const Json& value, const std::string& context) {
    if (!value.is_number()) throw Error(context + ": expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) throw Error(context + ": not a finite number");
    return x;
}

void writeJsonFile(const std::string& path, const Json& value, int indent) {
    writeFileAtomic(path, value.dump(indent) + "\n");
}

void requireFormat(const Json& doc, const std::string& expected, const std::string& context) {
    if (!doc.is_object()) throw Error(context + ": expected a JSON object with \"format\": \"" + expected + "\"");
    auto it = doc.find("format");
    if (it == doc.end() || !it->is_string())
        throw Error(context + ": missing \"format\" field (expected \"" + expected + "\")");
    if (it->get<std::string>() != expected)
        throw Error(context + ": format is \"" + it->get<std::string>() + "\", expected \"" + expected + "\"");
}

const Json& requireField(const Json& doc, const std::string& key, const std::string& context) {
    auto it = doc.find(key);
    if (it == doc.end()) throw Error(context + ": missing field '" + key + "'");
    return *it;
}

Vec3 vec3FromJson(const Json& value, const std::string& context) {
    if (!value.is_array() || value.size() != 3) throw Error(context + ": expected [x, y, z]");
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
        if (!value[i].is_number()) throw Error(context + ": expected numbers in [x, y, z]");
        v[i] = value[i].get<double>();
    }
    return v;
}

Json vec3ToJson(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

}  // namespace likeness

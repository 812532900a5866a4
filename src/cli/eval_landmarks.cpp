#include "cli/eval_landmarks.h"

#include <cmath>

#include "core/error.h"
#include "core/json_file.h"

namespace likeness::cli {

std::vector<EvalDowel> readEvalDowels(const std::string& path) {
    const Json doc = readJsonFile(path);
    requireFormat(doc, "likeness-dowels/1", path);
    if (const auto units = doc.find("units"); units != doc.end() && *units != "mm")
        throw Error(path + ": units must be \"mm\"");
    const Json& list = requireField(doc, "dowels", path);
    if (!list.is_array()) throw Error(path + ": 'dowels' must be an array");
    std::vector<EvalDowel> dowels;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Json& d = list[i];
        const std::string where = path + ": dowels[" + std::to_string(i) + "]";
        if (!d.is_object()) throw Error(where + ": expected an object");
        EvalDowel e;
        if (const auto name = d.find("name"); name != d.end() && !name->is_null()) {
            if (!name->is_string()) throw Error(where + ".name: expected a string");
            e.name = name->get<std::string>();
        }
        e.position = vec3FromJson(requireField(d, "position", where), where + ".position");
        if (!e.position.allFinite()) throw Error(where + ".position: not finite");
        if (const auto dir = d.find("direction"); dir != d.end() && !dir->is_null()) {
            const Vec3 v = vec3FromJson(*dir, where + ".direction");
            if (!v.allFinite() || v.norm() < 1e-12) throw Error(where + ".direction: expected a non-zero vector");
            e.direction = v.normalized();
        }
        if (const auto depth = d.find("depth_mm"); depth != d.end() && !depth->is_null()) {
            if (!depth->is_number() || !std::isfinite(depth->get<double>()) || depth->get<double>() < 0.0)
                throw Error(where + ".depth_mm: expected a number >= 0");
            e.depth = depth->get<double>();
        }
        dowels.push_back(std::move(e));
    }
    return dowels;
}

}  // namespace likeness::cli

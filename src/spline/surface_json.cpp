#include "spline/surface_json.h"

#include "core/error.h"

namespace likeness::spline {

Json surfaceToJson(const HierarchicalSurface& s) {
    const SurfaceDomain& d = s.domain(0);
    Json doc;
    doc["format"] = kSurfaceFormat;
    doc["units"] = "mm";
    doc["domain"] = {{"cells_u", d.cellsU}, {"cells_v", d.cellsV}, {"periodic_u", d.periodicU}, {"closed_crown", d.closedCrown}};
    Json level0 = Json::array();
    for (const Vec3& p : s.level0Unknowns()) level0.push_back(vec3ToJson(p));
    doc["level0"] = std::move(level0);
    Json levels = Json::array();
    for (int l = 1; l < s.levelCount(); ++l) {
        Json cells = Json::array();
        for (const auto& c : s.refinedCells(l)) cells.push_back({c[0], c[1]});
        Json offsets = Json::array();
        for (const auto& [i, j] : s.activeControlPoints(l)) {
            const Vec3 o = s.offset(l, i, j);
            if (o != Vec3::Zero()) offsets.push_back({i, j, o.x(), o.y(), o.z()});
        }
        levels.push_back({{"refined_cells", std::move(cells)}, {"offsets", std::move(offsets)}});
    }
    doc["levels"] = std::move(levels);
    return doc;
}

HierarchicalSurface surfaceFromJson(const Json& doc, const std::string& context) {
    requireFormat(doc, kSurfaceFormat, context);
    try {
        if (doc.contains("units") && doc["units"] != "mm")
            throw Error(context + ": units must be \"mm\", got " + doc["units"].dump());
        const Json& jd = requireField(doc, "domain", context);
        SurfaceDomain d;
        d.cellsU = requireField(jd, "cells_u", context + ": domain").get<int>();
        d.cellsV = requireField(jd, "cells_v", context + ": domain").get<int>();
        d.periodicU = requireField(jd, "periodic_u", context + ": domain").get<bool>();
        d.closedCrown = requireField(jd, "closed_crown", context + ": domain").get<bool>();
        d.validate();
        const Json& j0 = requireField(doc, "level0", context);
        const std::size_t unknowns = d.closedCrown ? static_cast<std::size_t>(d.cellsV) * d.columns() + 4 : d.size();
        if (!j0.is_array() || j0.size() != unknowns)
            throw Error(context + ": level0 must hold " + std::to_string(unknowns) + " points for this domain, has " +
                        std::to_string(j0.is_array() ? j0.size() : 0));
        std::vector<Vec3> values;
        for (std::size_t k = 0; k < j0.size(); ++k)
            values.push_back(vec3FromJson(j0[k], context + ": level0[" + std::to_string(k) + "]"));
        HierarchicalSurface s{TensorSurface(d)};
        s.setLevel0Unknowns(values);
        const Json& levels = requireField(doc, "levels", context);
        if (!levels.is_array() || levels.size() + 1 > static_cast<std::size_t>(kMaxLevels))
            throw Error(context + ": levels: expected a list of at most " + std::to_string(kMaxLevels - 1) +
                        " refined levels");
        for (std::size_t l = 0; l < levels.size(); ++l) {
            const std::string where = context + ": levels[" + std::to_string(l) + "]";
            std::vector<std::array<int, 2>> cells;
            for (const Json& c : requireField(levels[l], "refined_cells", where)) {
                if (!c.is_array() || c.size() != 2) throw Error(where + ": refined cell must be [cu, cv]");
                cells.push_back({c[0].get<int>(), c[1].get<int>()});
            }
            const int level = static_cast<int>(l) + 1;
            s.refine(level - 1, cells);
            std::vector<std::array<int, 2>> points;
            std::vector<Vec3> offsets;
            for (const Json& o : requireField(levels[l], "offsets", where)) {
                if (!o.is_array() || o.size() != 5) throw Error(where + ": offset must be [i, j, x, y, z]");
                points.push_back({o[0].get<int>(), o[1].get<int>()});
                offsets.emplace_back(o[2].get<double>(), o[3].get<double>(), o[4].get<double>());
            }
            s.setOffsets(level, points, offsets);
        }
        return s;
    } catch (const Json::exception& e) {
        throw Error(context + ": malformed surface: " + e.what());
    }
}

void saveSurface(const std::string& path, const HierarchicalSurface& surface) {
    writeJsonFile(path, surfaceToJson(surface), -1);
}

HierarchicalSurface loadSurface(const std::string& path) { return surfaceFromJson(readJsonFile(path), path); }

}  // namespace likeness::spline

#include "project/project_file.h"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "forensic/depth_lookup.h"
#include "forensic/dowel_file.h"
#include "growth/growth_landmark_file.h"
#include "growth/growth_weights_file.h"
#include "reconstruction/template_library.h"
#include "spline/hierarchical_surface.h"

namespace likeness::project {
namespace {

namespace fs = std::filesystem;

// Checked access to one JSON object; errors read "<file>: <field path>: <what>".
class Reader {
  public:
    Reader(const Json& value, std::string file, std::string path)
        : value_(value), file_(std::move(file)), path_(std::move(path)) {
        if (!value_.is_object()) fail("expected an object");
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
    }
    std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
    [[noreturn]] void failField(const std::string& key, const std::string& what) const {
        throw Error(file_ + ": " + field(key) + ": " + what);
    }

    bool has(const std::string& key) const { return value_.contains(key) && !value_[key].is_null(); }
    const Json& at(const std::string& key) const {
        if (!value_.contains(key)) failField(key, "missing field");
        return value_[key];
    }
    Reader object(const std::string& key) const { return Reader(at(key), file_, field(key)); }

    std::string string(const std::string& key) const {
        const Json& v = at(key);
        if (!v.is_string()) failField(key, "expected a string");
        return v.get<std::string>();
    }
    double number(const std::string& key) const { return numberOf(at(key), field(key)); }
    double positive(const std::string& key) const {
        const double x = number(key);
        if (!(x > 0)) failField(key, "must be positive");
        return x;
    }
    int integer(const std::string& key) const { return integerOf(at(key), field(key)); }
    bool boolean(const std::string& key) const {
        const Json& v = at(key);
        if (!v.is_boolean()) failField(key, "expected true or false");
        return v.get<bool>();
    }
    const Json& array(const std::string& key) const {
        const Json& v = at(key);
        if (!v.is_array()) failField(key, "expected an array");
        return v;
    }
    Vec3 unitVector(const std::string& key) const {
        const Json& v = at(key);
        if (!v.is_array() || v.size() != 3) failField(key, "expected [x, y, z]");
        Vec3 x;
        for (int k = 0; k < 3; ++k) x[k] = numberOf(v[k], field(key));
        if (std::abs(x.norm() - 1.0) > 1e-9) failField(key, "must be a unit vector");
        return x;
    }
    // A path relative to `folder` (or absolute), returned absolute; "" stays "".
    std::string pathIn(const std::string& key, const std::string& folder) const {
        const std::string p = string(key);
        if (p.empty()) return p;
        const fs::path path(p);
        return (path.is_absolute() ? path : fs::path(folder) / path).lexically_normal().string();
    }

    double numberOf(const Json& v, const std::string& where) const {
        if (!v.is_number()) throw Error(file_ + ": " + where + ": expected a number");
        const double x = v.get<double>();
        if (!std::isfinite(x)) throw Error(file_ + ": " + where + ": not a finite number");
        return x;
    }
    int integerOf(const Json& v, const std::string& where) const {
        if (!v.is_number_integer()) throw Error(file_ + ": " + where + ": expected an integer");
        return v.get<int>();
    }
    const std::string& file() const { return file_; }

  private:
    const Json& value_;
    std::string file_, path_;
};

std::string relativePath(const std::string& path, const std::string& folder) {
    if (path.empty()) return path;
    return fs::path(path).lexically_normal().lexically_relative(folder).string();
}

Json meshToJson(const MeshSource& m, const std::string& folder) {
    return {{"mesh", relativePath(m.path, folder)}, {"scale", m.scale}};
}

MeshSource meshFromJson(const Reader& r, const std::string& folder) {
    MeshSource m;
    m.path = r.pathIn("mesh", folder);
    if (m.path.empty()) r.failField("mesh", "must name a mesh file");
    m.scale = r.positive("scale");
    return m;
}

Json skullToJson(const SkullSource& source, const std::string& folder) {
    Json skull = meshToJson(source.mesh, folder);
    skull["ct"] = nullptr;
    if (source.ct) {
        const CtSource& ct = *source.ct;
        skull["ct"] = {{"volume", relativePath(ct.volume, folder)}, {"bone_threshold", ct.boneThreshold}};
        if (ct.skinThreshold) skull["ct"]["skin_threshold"] = *ct.skinThreshold;
    }
    return skull;
}

SkullSource skullFromJson(const Reader& s, const std::string& folder) {
    SkullSource skull;
    skull.mesh = meshFromJson(s, folder);
    if (s.has("ct")) {
        const Reader c = s.object("ct");
        CtSource ct;
        ct.volume = c.pathIn("volume", folder);
        ct.boneThreshold = c.number("bone_threshold");
        if (c.has("skin_threshold")) ct.skinThreshold = c.number("skin_threshold");
        skull.ct = ct;
    }
    return skull;
}

Json growthToJson(const GrowthPart& g, const std::string& folder) {
    return {{"mesh", g.mesh ? meshToJson(*g.mesh, folder) : Json(nullptr)},
            {"landmarks", relativePath(g.landmarksFile, folder)},
            {"weights", relativePath(g.weightsFile, folder)},
            {"age", {{"from", g.ages.from}, {"to", g.ages.to}}},
            {"original_skull", g.originalSkull ? skullToJson(*g.originalSkull, folder) : Json(nullptr)}};
}

GrowthPart growthFromJson(const Reader& r, const std::string& folder) {
    GrowthPart g;
    if (r.has("mesh"))
        g.mesh = meshFromJson(r.object("mesh"), folder);
    else
        r.at("mesh");
    g.landmarksFile = r.pathIn("landmarks", folder);
    g.weightsFile = r.pathIn("weights", folder);
    const Reader age = r.object("age");
    g.ages.from = age.number("from");
    g.ages.to = age.number("to");
    for (const char* field : {"from", "to"})
        if (!growth::plausibleAge(age.number(field)))
            age.failField(field, "must be an age " + growth::ageRangeText());
    if (r.has("original_skull"))
        g.originalSkull = skullFromJson(r.object("original_skull"), folder);
    else
        r.at("original_skull");
    return g;
}

Json index2(const std::array<int, 2>& a) {
    return Json::array({a[0], a[1]});
}

std::array<int, 2> index2From(const Reader& r, const Json& v, const std::string& where) {
    if (!v.is_array() || v.size() != 2) throw Error(r.file() + ": " + where + ": expected [a, b]");
    return {r.integerOf(v[0], where), r.integerOf(v[1], where)};
}

std::vector<int> levelsFrom(const Reader& r, const Json& list, const std::string& where) {
    if (!list.is_array()) throw Error(r.file() + ": " + where + ": expected an array of levels");
    std::vector<int> levels;
    for (const Json& l : list) {
        const int level = r.integerOf(l, where);
        if (level < 0) throw Error(r.file() + ": " + where + ": levels are 0 or more");
        levels.push_back(level);
    }
    return levels;
}

}  // namespace

const char* stepName(int step) {
    static const char* const names[kStepCount] = {"Skull", "Dowels", "Fit", "Sculpt", "Variants", "Compare", "Export"};
    return step >= 1 && step <= kStepCount ? names[step - 1] : "?";
}

void requireCylinderOutline(const std::vector<Vec3>& outline, const std::string& where) {
    if (outline.size() < 3)
        throw Error(where + ": an outline needs at least 3 points (it has " + std::to_string(outline.size()) + ")");
    for (const Vec3& q : outline)
        if (!q.allFinite()) throw Error(where + ": an outline point is not finite");
}

std::string absolutePath(const std::string& path) {
    return fs::absolute(fs::path(path)).lexically_normal().string();
}

std::string projectFolder(const std::string& path) {
    return fs::absolute(fs::path(path)).lexically_normal().parent_path().string();
}

Json outlinesToJson(const std::vector<std::vector<Vec3>>& outlines) {
    Json out = Json::array();
    for (const auto& outline : outlines) {
        Json points = Json::array();
        for (const Vec3& q : outline) points.push_back(vec3ToJson(q));
        out.push_back(std::move(points));
    }
    return out;
}

Json planToJson(const PlanSpec& plan) {
    Json steps = Json::array();
    for (const fitting::FitStep& s : plan.steps) steps.push_back({{"level", s.level}, {"df", s.displacementFraction}});
    Json sets = Json::object();
    for (const auto& [name, levels] : plan.dataSetLevels) sets[name] = levels;
    return {{"steps", std::move(steps)},
            {"data_sets", std::move(sets)},
            {"tangents", plan.tangents},
            {"extra_dowels", plan.extraDowels},
            {"method", methods::methodName(plan.method)},
            {"prior", plan.prior},
            {"modes", plan.modeCount},
            {"cylinder_outlines", outlinesToJson(plan.cylinderOutlines)}};
}

Json projectToJson(const Project& p, const std::string& folder) {
    Json doc{{"format", kProjectFormat}, {"units", "mm"}};
    doc["skull"] = p.skull ? skullToJson(*p.skull, folder) : Json(nullptr);
    doc["orientation"] = nullptr;
    if (p.orientation)
        doc["orientation"] = {{"front", vec3ToJson(p.orientation->front)}, {"up", vec3ToJson(p.orientation->up)}};
    doc["landmark_set"] = p.landmarkSet;
    Json dowels = Json::array();
    for (const forensic::Dowel& d : p.dowels) dowels.push_back(forensic::dowelToJson(d));
    doc["dowels"] = std::move(dowels);
    doc["template"] = reconstruction::isTemplateName(p.templateHead) ? p.templateHead : relativePath(p.templateHead, folder);

    Json tables = Json::array();
    for (const VariantChoice& v : p.variants.variants) tables.push_back({{"name", v.name}, {"table", v.table}});
    doc["variants"] = {{"tables", std::move(tables)}, {"active", p.variants.active}, {"fill", p.variants.fill}};
    if (!p.variants.tableFiles.empty()) {
        Json files = Json::array();
        for (const std::string& f : p.variants.tableFiles) files.push_back(relativePath(f, folder));
        doc["variants"]["table_files"] = std::move(files);
    }

    doc["plan"] = planToJson(p.plan);

    Json refined = Json::array();
    for (const auto& [level, cells] : p.sculpt.refined) {
        Json list = Json::array();
        for (const CellIndex& c : cells) list.push_back(index2(c));
        refined.push_back({{"level", level}, {"cells", std::move(list)}});
    }
    Json offsets = Json::array();
    for (const auto& [level, points] : p.sculpt.offsets) {
        Json list = Json::array();
        for (const auto& [ij, o] : points) list.push_back({ij[0], ij[1], o.x(), o.y(), o.z()});
        offsets.push_back({{"level", level}, {"points", std::move(list)}});
    }
    doc["sculpt"] = {{"refined", std::move(refined)}, {"offsets", std::move(offsets)}};

    doc["steps"] = {{"current", p.steps.current}, {"complete", p.steps.complete}};
    doc["truth"] = p.truth ? meshToJson(*p.truth, folder) : Json(nullptr);
    doc["export"] = {{"mesh", relativePath(p.exports.mesh, folder)},
                     {"turntable_angles", p.exports.turntableAngles},
                     {"image_size", {p.exports.imageWidth, p.exports.imageHeight}}};
    if (p.growth) doc["growth"] = growthToJson(*p.growth, folder);  // optional: older projects have none
    return doc;
}

std::string projectText(const Project& project, const std::string& folder) {
    return projectToJson(project, folder).dump(1) + "\n";
}

Project projectFromJson(const Json& doc, const std::string& folder, const std::string& context) {
    requireFormat(doc, kProjectFormat, context);
    const Reader r(doc, context, "");
    if (r.string("units") != "mm") r.failField("units", "must be \"mm\"");
    Project p;

    if (r.has("skull")) {
        p.skull = skullFromJson(r.object("skull"), folder);
    } else {
        r.at("skull");
    }
    if (r.has("orientation")) {
        const Reader o = r.object("orientation");
        SkullOrientation orientation{o.unitVector("front"), o.unitVector("up")};
        if (std::abs(orientation.front.dot(orientation.up)) > 1e-9) o.fail("front and up must be orthogonal");
        p.orientation = orientation;
    } else {
        r.at("orientation");
    }

    p.landmarkSet = r.string("landmark_set");
    const Json& dowels = r.array("dowels");
    std::set<std::string> names;
    for (std::size_t i = 0; i < dowels.size(); ++i) {
        const std::string where = context + ": dowels[" + std::to_string(i) + "]";
        forensic::Dowel d = forensic::dowelFromJson(dowels[i], where);
        if (!d.name.empty() && !names.insert(d.name).second) throw Error(where + ": duplicate name '" + d.name + "'");
        p.dowels.push_back(std::move(d));
    }
    p.templateHead = reconstruction::isTemplateName(r.string("template")) ? r.string("template") : r.pathIn("template", folder);

    {
        const Reader v = r.object("variants");
        if (v.has("table_files")) {
            const Json& files = v.array("table_files");
            for (std::size_t k = 0; k < files.size(); ++k) {
                const std::string where = "variants.table_files[" + std::to_string(k) + "]";
                if (!files[k].is_string() || files[k].get<std::string>().empty())
                    throw Error(context + ": " + where + ": expected a file name");
                const fs::path f(files[k].get<std::string>());
                p.variants.tableFiles.push_back(
                    (f.is_absolute() ? f : fs::path(folder) / f).lexically_normal().string());
            }
        }
        const Json& tables = v.array("tables");
        std::set<std::string> seen;
        for (std::size_t k = 0; k < tables.size(); ++k) {
            const Reader t(tables[k], context, "variants.tables[" + std::to_string(k) + "]");
            VariantChoice choice{t.string("name"), t.string("table")};
            if (choice.name.empty()) t.failField("name", "must not be empty");
            if (!seen.insert(choice.name).second) t.failField("name", "'" + choice.name + "' given twice");
            p.variants.variants.push_back(choice);
        }
        p.variants.active = v.string("active");
        if (!p.variants.active.empty() && !seen.count(p.variants.active))
            v.failField("active", "'" + p.variants.active + "' is not one of the tables");
        if (p.variants.active.empty() && !seen.empty()) v.failField("active", "must name one of the tables");
        p.variants.fill = v.string("fill");
        try {
            forensic::parseFillPolicy(p.variants.fill);
        } catch (const Error& e) {
            v.failField("fill", e.what());
        }
    }

    {
        const Reader plan = r.object("plan");
        const Json& steps = plan.array("steps");
        for (std::size_t k = 0; k < steps.size(); ++k) {
            const Reader s(steps[k], context, "plan.steps[" + std::to_string(k) + "]");
            fitting::FitStep step{s.integer("level"), s.number("df")};
            if (step.level < 0 || step.level >= spline::kMaxLevels)
                s.failField("level", "must be 0 to " + std::to_string(spline::kMaxLevels - 1));
            if (!(step.displacementFraction > 0 && step.displacementFraction <= 1))
                s.failField("df", "must lie in (0, 1]");
            p.plan.steps.push_back(step);
        }
        const Json& sets = plan.at("data_sets");
        if (!sets.is_object()) plan.failField("data_sets", "expected an object");
        for (const auto& item : sets.items())
            p.plan.dataSetLevels[item.key()] = levelsFrom(r, item.value(), "plan.data_sets." + item.key());
        p.plan.tangents = plan.boolean("tangents");
        p.plan.extraDowels = plan.boolean("extra_dowels");
        if (plan.has("method")) {
            const std::string method = plan.string("method");
            try {
                p.plan.method = methods::parseMethod(method, "method");
            } catch (const Error& e) {
                plan.failField("method", e.what());
            }
        }
        if (plan.has("prior")) {
            p.plan.prior = plan.string("prior");
            if (p.plan.prior != "modes" && p.plan.prior != "none")
                plan.failField("prior", "expected \"modes\" or \"none\", got \"" + p.plan.prior + "\"");
        }
        if (plan.has("modes")) {
            const Json& m = plan.at("modes");
            if (!m.is_number_integer() || m.get<int>() < -1) plan.failField("modes", "expected an integer >= -1");
            p.plan.modeCount = m.get<int>();
        }
        if (plan.has("cylinder_outlines")) {
            const Json& outlines = plan.array("cylinder_outlines");
            for (std::size_t k = 0; k < outlines.size(); ++k) {
                const std::string where = "plan.cylinder_outlines[" + std::to_string(k) + "]";
                if (!outlines[k].is_array()) throw Error(context + ": " + where + ": expected an array of [x, y, z]");
                std::vector<Vec3> outline;
                for (std::size_t i = 0; i < outlines[k].size(); ++i) {
                    const Json& q = outlines[k][i];
                    const std::string at = where + "[" + std::to_string(i) + "]";
                    if (!q.is_array() || q.size() != 3) throw Error(context + ": " + at + ": expected [x, y, z]");
                    outline.push_back(Vec3(r.numberOf(q[0], at), r.numberOf(q[1], at), r.numberOf(q[2], at)));
                }
                try {
                    requireCylinderOutline(outline, where);
                } catch (const Error& e) {
                    throw Error(context + ": " + e.what());
                }
                p.plan.cylinderOutlines.push_back(std::move(outline));
            }
        }
    }

    {
        const Reader s = r.object("sculpt");
        const Json& refined = s.array("refined");
        for (std::size_t k = 0; k < refined.size(); ++k) {
            const Reader e(refined[k], context, "sculpt.refined[" + std::to_string(k) + "]");
            const int level = e.integer("level");
            if (level < 0 || level >= spline::kMaxLevels)
                e.failField("level", "must be 0 to " + std::to_string(spline::kMaxLevels - 1));
            const Json& cells = e.array("cells");
            for (const Json& c : cells) p.sculpt.refined[level].insert(index2From(r, c, e.field("cells")));
        }
        const Json& offsets = s.array("offsets");
        for (std::size_t k = 0; k < offsets.size(); ++k) {
            const Reader e(offsets[k], context, "sculpt.offsets[" + std::to_string(k) + "]");
            const int level = e.integer("level");
            if (level < 0 || level >= spline::kMaxLevels)
                e.failField("level", "must be 0 to " + std::to_string(spline::kMaxLevels - 1));
            const Json& points = e.array("points");
            for (const Json& q : points) {
                const std::string where = e.field("points");
                if (!q.is_array() || q.size() != 5) e.failField("points", "expected [i, j, x, y, z]");
                const ControlIndex ij{r.integerOf(q[0], where), r.integerOf(q[1], where)};
                const Vec3 offset(r.numberOf(q[2], where), r.numberOf(q[3], where), r.numberOf(q[4], where));
                if (!(offset.norm() <= kMaxSculptOffsetMm))
                    e.failField("points", "an offset is longer than " + std::to_string(int(kMaxSculptOffsetMm)) + " mm");
                p.sculpt.offsets[level][ij] = offset;
            }
        }
    }

    {
        const Reader s = r.object("steps");
        p.steps.current = s.integer("current");
        if (p.steps.current < 1 || p.steps.current > kStepCount) s.failField("current", "must lie in 1..7");
        for (const Json& c : s.array("complete")) {
            const int step = r.integerOf(c, s.field("complete"));
            if (step < 1 || step > kStepCount) s.failField("complete", "steps lie in 1..7");
            p.steps.complete.insert(step);
        }
    }
    if (r.has("truth"))
        p.truth = meshFromJson(r.object("truth"), folder);
    else
        r.at("truth");
    {
        const Reader e = r.object("export");
        p.exports.mesh = e.pathIn("mesh", folder);
        p.exports.turntableAngles = e.integer("turntable_angles");
        if (p.exports.turntableAngles < 1 || p.exports.turntableAngles > kMaxTurntableAngles)
            e.failField("turntable_angles", "must be 1 to " + std::to_string(kMaxTurntableAngles));
        const Json& size = e.array("image_size");
        if (size.size() != 2) e.failField("image_size", "expected [width, height]");
        p.exports.imageWidth = r.integerOf(size[0], e.field("image_size"));
        p.exports.imageHeight = r.integerOf(size[1], e.field("image_size"));
        for (int side : {p.exports.imageWidth, p.exports.imageHeight})
            if (side < 16 || side > kMaxImageSide)
                e.failField("image_size", "each side must be 16 to " + std::to_string(kMaxImageSide) + " pixels");
    }
    if (r.has("growth")) p.growth = growthFromJson(r.object("growth"), folder);
    return p;
}

std::uint64_t nextGrowthRevision() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

void writeGrowthFiles(const GrowthPart& growth, const std::string& context, const std::string& meshName) {
    if (growth.landmarksFile.empty() || growth.weightsFile.empty())
        throw Error(context + ": growth: the landmarks and weights files are not named");
    growth::GrowthLandmarkSet landmarks = growth.landmarks;
    landmarks.mesh = meshName;
    growth::writeGrowthLandmarks(growth.landmarksFile, landmarks);
    if (growth.layers.weights.vertexCount > 0)
        growth::writeGrowthWeights(growth.weightsFile, growth.layers.weights, meshName);
}

void readGrowthFiles(GrowthPart& growth) {
    if (!growth.landmarksFile.empty())  // the workspace may have no landmarks yet
        growth.landmarks = growth::readGrowthLandmarks(growth.landmarksFile, growth::EmptyLandmarks::Allowed);
    if (!growth.weightsFile.empty() && fs::exists(growth.weightsFile))
        growth.layers.weights = growth::readGrowthWeights(growth.weightsFile);
    growth.layers.revision = nextGrowthRevision();
}

std::string defaultGrowthFile(const std::string& projectPath, const std::string& kind) {
    fs::path p = fs::absolute(fs::path(projectPath)).lexically_normal();
    std::string stem = p.filename().string();
    for (const char* suffix : {".likeness.json", ".json"})
        if (stem.size() > std::string(suffix).size() && stem.ends_with(suffix)) {
            stem.resize(stem.size() - std::string(suffix).size());
            break;
        }
    return (p.parent_path() / (stem + ".growth-" + kind + ".json")).string();
}

void writeProject(const std::string& path, const Project& project) {
    // The sidecars first: a project file never names growth files that were not written.
    if (project.growth) {
        const GrowthPart& g = *project.growth;
        const std::string grown = g.mesh ? g.mesh->path : project.skull ? project.skull->mesh.path : std::string();
        writeGrowthFiles(g, path, fs::path(grown).filename().string());
    }
    writeFileAtomic(path, projectText(project, projectFolder(path)));
}

Project readProject(const std::string& path) {
    Project p = projectFromJson(readJsonFile(path), projectFolder(path), path);
    if (p.growth) readGrowthFiles(*p.growth);
    return p;
}

}  // namespace likeness::project

#include "document/case_commands.h"

#include "project/project_case.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "evaluation/face_region.h"
#include "forensic/assets_directory.h"
#include "forensic/depth_lookup.h"
#include "forensic/tissue_depth_table.h"
#include "project/project_file.h"
#include "raycast/ray_scene.h"

namespace likeness::document {
namespace {

namespace fs = std::filesystem;

void requireScale(double scale, const std::string& what) {
    if (!(std::isfinite(scale) && scale > 0)) throw Error(what + ": the unit scale must be a positive number");
}

project::MeshSource absoluteMesh(project::MeshSource m, const std::string& what) {
    if (m.path.empty()) throw Error(what + ": no mesh file given");
    requireScale(m.scale, what + " " + m.path);
    m.path = project::absolutePath(m.path);
    return m;
}

// Checks a plan against a head of `levels` levels (0: no template yet, the levels are not checked).
void checkPlan(const project::PlanSpec& plan, int levels) {
    for (std::size_t k = 0; k < plan.cylinderOutlines.size(); ++k)
        project::requireCylinderOutline(plan.cylinderOutlines[k],
                                        "fit plan: cylinder outline " + std::to_string(k + 1));
    for (const fitting::FitStep& s : plan.steps) {
        if (!(s.displacementFraction > 0 && s.displacementFraction <= 1))
            throw Error("fit plan: level " + std::to_string(s.level) +
                        ": the displacement fraction must lie in (0, 1]");
        if (s.level < 0 || (levels > 0 && s.level >= levels))
            throw Error("fit plan: the template has no level " + std::to_string(s.level) + " (it has " +
                        std::to_string(levels) + ")");
    }
    for (const auto& [name, list] : plan.dataSetLevels) {
        if (name.empty()) throw Error("fit plan: a data set needs a name");
        for (int level : list)
            if (level < 0 || (levels > 0 && level >= levels))
                throw Error("fit plan: data set '" + name + "' is bound to level " + std::to_string(level) +
                            ", which the template lacks");
    }
}

int templateLevels(const Document& doc) {
    return doc.project().templateHead.empty() ? 0 : doc.templateHead().surface.levelCount();
}

}  // namespace

std::unique_ptr<Command> loadSkull(const project::SkullSource& source) {
    return replacePart("Load skull " + fs::path(source.mesh.path).filename().string(), &project::Project::skull,
                       [=](const Document& doc) {
                           project::SkullSource s = source;
                           s.mesh = absoluteMesh(s.mesh, "skull");
                           if (s.ct) {
                               if (s.ct->volume.empty()) throw Error("skull: the CT source names no volume");
                               s.ct->volume = project::absolutePath(s.ct->volume);
                           }
                           doc.loadSkull(s);
                           return std::optional<project::SkullSource>(s);
                       });
}

std::unique_ptr<Command> orientSkull(const Vec3& front, const Vec3& up) {
    return replacePart("Orient skull", &project::Project::orientation, [=](const Document&) {
        if (!front.allFinite() || !up.allFinite() || front.norm() < 1e-9)
            throw Error("skull orientation: front must be a finite, non-zero vector");
        project::SkullOrientation o;
        o.front = front.normalized();
        const Vec3 u = up - up.dot(o.front) * o.front;
        if (u.norm() < 1e-6 * std::max(1.0, up.norm()))
            throw Error("skull orientation: up must be non-zero and not parallel to front");
        o.up = u.normalized();
        o.up -= o.up.dot(o.front) * o.front;  // orthogonal to rounding
        return std::optional<project::SkullOrientation>(o);
    });
}

std::optional<project::SkullOrientation> orientationFromLandmarks(const Document& document) {
    return project::orientationFromDowels(document.project().dowels);
}

std::unique_ptr<Command> setTemplate(const std::string& path) {
    return replacePart("Choose template " + fs::path(path).filename().string(), &project::Project::templateHead,
                       [=](const Document& doc) {
                           if (path.empty()) throw Error("template: no file given");
                           const std::string p = project::absolutePath(path);
                           doc.loadTemplate(p);
                           return p;
                       });
}

std::unique_ptr<Command> setLandmarkSet(const std::string& name) {
    return replacePart("Choose catalogue " + name, &project::Project::landmarkSet, [=](const Document&) {
        forensic::loadLandmarkCatalogue(forensic::assetsDirectory(), name);  // throws for an unknown catalogue
        return name;
    });
}

std::unique_ptr<Command> setPlan(const project::PlanSpec& plan) {
    return replacePart("Change the fit plan", &project::Project::plan, [=](const Document& doc) {
        checkPlan(plan, templateLevels(doc));
        return plan;
    });
}

std::unique_ptr<Command> addCylinderOutline(const std::vector<Vec3>& points) {
    return replacePart("Draw a cylinder outline", &project::Project::plan, [=](const Document& doc) {
        if (!doc.project().skull) throw Error("cylinder outline: no skull loaded");
        project::PlanSpec plan = doc.project().plan;
        const std::string where = "cylinder outline " + std::to_string(plan.cylinderOutlines.size() + 1);
        project::requireCylinderOutline(points, where);
        std::vector<Vec3> outline;
        for (const Vec3& q : points) {
            const raycast::ClosestPoint c = doc.skull().scene().closestPoint(q);
            if (c.distance > 5.0)
                throw Error(where + ": a point lies " + std::to_string(c.distance) +
                            " mm from the skull (it must be on it)");
            outline.push_back(c.point);
        }
        plan.cylinderOutlines.push_back(std::move(outline));
        return plan;
    });
}

std::unique_ptr<Command> removeCylinderOutline(std::size_t index) {
    return replacePart("Remove a cylinder outline", &project::Project::plan, [=](const Document& doc) {
        project::PlanSpec plan = doc.project().plan;
        if (index >= plan.cylinderOutlines.size())
            throw Error("no cylinder outline " + std::to_string(index + 1) + " (the plan has " +
                        std::to_string(plan.cylinderOutlines.size()) + ")");
        plan.cylinderOutlines.erase(plan.cylinderOutlines.begin() + static_cast<std::ptrdiff_t>(index));
        return plan;
    });
}

std::unique_ptr<Command> setTangentFitting(bool on) {
    return replacePart(on ? "Fit tangent planes" : "Fit tips only", &project::Project::plan, [=](const Document& doc) {
        project::PlanSpec plan = doc.project().plan;
        plan.tangents = on;
        return plan;
    });
}

std::unique_ptr<Command> setVariants(const project::VariantSet& variants) {
    return replacePart("Choose depth tables", &project::Project::variants, [=](const Document& doc) {
        std::set<std::string> names;
        for (const project::VariantChoice& v : variants.variants) {
            if (v.name.empty()) throw Error("variants: every variant needs a name (table " + v.table + ")");
            if (!names.insert(v.name).second) throw Error("variants: the name '" + v.name + "' is given twice");
            doc.depthLibrary().resolve(v.table);  // throws for an unknown id, listing the closest
        }
        if (variants.active.empty() ? !names.empty() : !names.count(variants.active))
            throw Error("variants: the active variant '" + variants.active + "' is not one of them");
        forensic::parseFillPolicy(variants.fill);
        return variants;
    });
}

std::unique_ptr<Command> setActiveVariant(const std::string& name) {
    return replacePart("Show variant " + name, &project::Project::variants, [=](const Document& doc) {
        project::VariantSet v = doc.project().variants;
        bool found = false;
        for (const project::VariantChoice& c : v.variants) found = found || c.name == name;
        if (!found) throw Error("no variant '" + name + "'");
        v.active = name;
        return v;
    });
}

std::unique_ptr<Command> addDepthTableFile(const std::string& path) {
    return replacePart("Add depth tables " + fs::path(path).filename().string(), &project::Project::variants,
                       [=](const Document& doc) {
                           project::VariantSet v = doc.project().variants;
                           const std::string file = project::absolutePath(path);
                           if (std::find(v.tableFiles.begin(), v.tableFiles.end(), file) != v.tableFiles.end())
                               throw Error(file + ": already one of the project's tables");
                           if (!fs::is_regular_file(file)) throw Error(file + ": no such file");
                           forensic::TissueDepthLibrary probe = doc.depthLibrary();  // the tables so far
                           probe.addFile(file);                                      // throws naming the file
                           v.tableFiles.push_back(file);
                           return v;
                       });
}

std::unique_ptr<Command> removeDepthTableFile(const std::string& path) {
    return replacePart("Remove depth tables " + fs::path(path).filename().string(), &project::Project::variants,
                       [=](const Document& doc) {
                           project::VariantSet v = doc.project().variants;
                           const auto it = std::find(v.tableFiles.begin(), v.tableFiles.end(), path);
                           if (it == v.tableFiles.end()) throw Error(path + ": not one of the project's tables");
                           // A file that is gone or no longer reads gives no table, so nothing can use it
                           // (and the library would not load with it): it is removed without the check.
                           std::vector<forensic::TissueDepthTable> tables;
                           try {
                               tables = forensic::readTissueDepthCsv(path);
                           } catch (const Error&) {
                               tables.clear();
                           }
                           for (const forensic::TissueDepthTable& t : tables)
                               for (const project::VariantChoice& c : v.variants)
                                   if (doc.depthLibrary().resolve(c.table).id() == t.id())
                                       throw Error("variant '" + c.name + "' uses " + t.id() + " from " + path +
                                                   ": choose another table for it first");
                           v.tableFiles.erase(it);
                           return v;
                       });
}

std::unique_ptr<Command> setGroundTruth(const std::optional<project::MeshSource>& truth) {
    return replacePart(truth ? "Load ground truth " + fs::path(truth->path).filename().string() : "Remove ground truth",
                       &project::Project::truth, [=](const Document& doc) {
                           if (!truth) return std::optional<project::MeshSource>();
                           const project::MeshSource m = absoluteMesh(*truth, "ground truth");
                           doc.loadTruth(m);
                           return std::optional<project::MeshSource>(m);
                       });
}

std::unique_ptr<Command> setExportSettings(const project::ExportSettings& settings) {
    return replacePart("Change export settings", &project::Project::exports, [=](const Document&) {
        project::ExportSettings s = settings;
        if (s.turntableAngles < 1 || s.turntableAngles > project::kMaxTurntableAngles)
            throw Error("export: a turntable takes 1 to " + std::to_string(project::kMaxTurntableAngles) + " angles");
        for (int side : {s.imageWidth, s.imageHeight})
            if (side < 16 || side > project::kMaxImageSide)
                throw Error("export: each side of the image must be 16 to " + std::to_string(project::kMaxImageSide) +
                            " pixels");
        if (!s.mesh.empty()) {
            const std::string ext = fs::path(s.mesh).extension().string();
            if (ext != ".glb" && ext != ".gltf" && ext != ".obj" && ext != ".ply" && ext != ".stl")
                throw Error("export: " + s.mesh + ": expected .glb, .gltf, .obj, .ply or .stl");
            s.mesh = project::absolutePath(s.mesh);
        }
        return s;
    });
}

std::unique_ptr<Command> setStep(int step, bool completeCurrent) {
    return replacePart("Go to step " + std::to_string(step) + ", " + project::stepName(step), &project::Project::steps,
                       [=](const Document& doc) {
                           if (step < 1 || step > project::kStepCount)
                               throw Error("there is no step " + std::to_string(step) + " (steps are 1..7)");
                           project::StepState s = doc.project().steps;
                           if (completeCurrent) s.complete.insert(s.current);
                           for (int k = 1; k < step; ++k)
                               if (!s.complete.count(k))
                                   throw Error("step " + std::to_string(step) + " (" + project::stepName(step) +
                                               ") is locked: finish step " + std::to_string(k) + " (" +
                                               project::stepName(k) + ") first");
                           s.current = step;
                           return s;
                       });
}

}  // namespace likeness::document

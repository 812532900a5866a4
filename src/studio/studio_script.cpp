#include "studio/studio_script.h"

#include <cstdio>
#include <new>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "forensic/dowel_file.h"
#include "forensic/rhine_placement.h"
#include "spline/control_net.h"
#include "document/case_commands.h"
#include "document/dowel_commands.h"
#include "document/growth_commands.h"
#include "document/sculpt_commands.h"
#include "studio/step_panels.h"
#include "studio/studio_export.h"

namespace likeness::studio {
namespace {

namespace fs = std::filesystem;

Vec3 vec3Of(const Json& v, const std::string& context) {
    if (!v.is_array() || v.size() != 3) throw Error(context + ": expected [x, y, z]");
    return Vec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

project::SkullOrientation orientationOf(const document::Document& document) {
    return document.project().orientation.value_or(project::SkullOrientation{});
}

}  // namespace

Vec3 noseTip(const document::Document& document) {
    const project::SkullOrientation o = orientationOf(document);
    const Vec3 up = o.up.normalized(), front = o.front.normalized(), left = up.cross(front);
    const std::string& active = document.project().variants.active;
    const std::vector<double> depths = document.depths(active);
    const auto tipOf = [&](const std::string& name) {
        const std::vector<forensic::Dowel>& dowels = document.placedDowels();
        for (std::size_t i = 0; i < dowels.size(); ++i)
            if (dowels[i].name == name) return Vec3(dowels[i].position + depths[i] * dowels[i].direction);
        throw Error("the nose tip needs the dowel '" + name + "'");
    };
    const Vec3 top = tipOf("end-of-nasals"), bottom = tipOf("mid-philtrum");
    const double high = top.dot(up), low = bottom.dot(up), mid = 0.5 * (top + bottom).dot(left);
    const mesh::TriangleMesh& face = document.activeFace().mesh;
    Vec3 best = top;
    double bestFront = -std::numeric_limits<double>::infinity();
    for (const Vec3& p : face.positions) {
        const double h = p.dot(up);
        if (h < low || h > high || std::abs(p.dot(left) - mid) > 12.0) continue;
        if (p.dot(front) > bestFront) bestFront = p.dot(front), best = p;
    }
    return best;
}

void runScript(StudioWindow& window, StudioApp& app, const std::string& path, const ScriptOptions& options) {
    const Json script = readJsonFile(path);
    requireFormat(script, "likeness-studio-script/1", path);
    const Json& commands = requireField(script, "commands", path);
    if (!commands.is_array()) throw Error(path + ": commands: expected a list of commands");
    const fs::path folder = fs::absolute(path).parent_path();
    const auto resolve = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (folder / p).string(); };
    document::Document& document = app.document();
    for (std::size_t k = 0; k < commands.size(); ++k) {
        const Json& c = commands[k];
        const std::string entry = path + ": commands[" + std::to_string(k) + "]";
        if (!c.is_object() || !c.contains("op") || !c["op"].is_string())
            throw Error(entry + ": expected an object with an \"op\" name, like {\"op\": \"fit\"}");
        const std::string op = c["op"].get<std::string>();
        const std::string context = entry + " (" + op + ")";
        const auto run = [&](std::unique_ptr<document::Command> command) {
            if (!app.execute(std::move(command))) throw Error(context + ": " + app.message());
        };
        try {
            if (op == "clear_dowels") {
                while (!document.project().dowels.empty()) run(document::removeDowel(document.project().dowels.size() - 1));
            } else if (op == "place_from_case") {
                const forensic::DowelSet set = forensic::readDowelFile(resolve(c.at("file").get<std::string>()));
                for (const forensic::Dowel& d : set.dowels) {
                    if (d.name.empty())
                        run(document::addExtraDowel(d.position, d.depthMm.value_or(0.0)));
                    else
                        run(document::placeDowel(d.name, d.position));
                }
            } else if (op == "method") {
                project::PlanSpec plan = document.project().plan;
                plan.method = methods::parseMethod(c.at("name").get<std::string>(), context + ": method");
                run(document::setPlan(plan));
            } else if (op == "cylinder_outline") {
                std::vector<Vec3> points;
                for (const Json& q : c.at("points")) points.push_back(vec3Of(q, context));
                run(document::addCylinderOutline(points));
            } else if (op == "place_automatically") {
                auto& s = StepPanels::state(app);  // the Dowels panel shows the result as after its button
                auto result = std::make_shared<std::remove_reference_t<decltype(*s.autoPlacement)>>();
                s.frankfurtTilt = static_cast<float>(c.value("frankfurt_tilt", 0.0));
                result->tilt = s.frankfurtTilt;
                result->skullKey = StepPanels::skullKey(document.project());
                result->dowels = document::automaticDowels(document, s.frankfurtTilt, &result->report);
                result->ready = result->applied = true;
                run(document::placeAutomatically(result->dowels));
                s.autoPlacement = result;
                if (options.verbose && !result->report.skipped.empty())
                    std::printf("  not placed: %s\n", forensic::describeSkipped(result->report.skipped).c_str());
            } else if (op == "place") {
                run(document::placeDowel(c.at("name").get<std::string>(), vec3Of(c.at("point"), context)));
            } else if (op == "step") {
                run(document::setStep(c.at("to").get<int>(), c.value("complete", true)));
            } else if (op == "fit") {
                app.ensureFace(true);
                app.refreshView();
                const document::Face& face = document.activeFace();
                if (options.verbose)
                    std::printf("  fit %s: tips max %.3f mm, mean %.3f mm\n", face.variant.c_str(),
                                face.fitted.fit.maxResidual, face.fitted.fit.meanResidual);
            } else if (op == "sculpt") {
                app.ensureFace(true);
                const document::Face& face = document.activeFace();
                int level = c.value("level", -1);
                if (level < 0) level += face.surface.levelCount();
                if (level < 0 || level >= face.surface.levelCount())
                    throw Error(context + ": level " + std::to_string(c.value("level", -1)) + ": the face has levels 0 to " +
                                std::to_string(face.surface.levelCount() - 1) + " (or -1 for the finest)");
                const Json& at = c.at("at");
                const Vec3 where =
                    at.is_string() && at == "nose-tip" ? noseTip(document) : vec3Of(at, context + ": at");
                const spline::ControlNet net = spline::controlNet(face.surface, level);
                if (net.points.empty())
                    throw Error(context + ": level " + std::to_string(level) + " has no control points");
                std::size_t nearest = 0;
                for (std::size_t i = 1; i < net.points.size(); ++i)
                    if ((net.points[i] - where).squaredNorm() < (net.points[nearest] - where).squaredNorm())
                        nearest = i;
                const Vec3 delta = c.contains("delta")
                                       ? vec3Of(c["delta"], context + ": delta")
                                       : c.value("offset_mm", 2.0) * orientationOf(document).front.normalized();
                run(document::moveControlPoints(level, net.logical[nearest], delta, c.value("radius", 0.0)));
            } else if (op == "variant") {
                run(document::setActiveVariant(c.at("name").get<std::string>()));
            } else if (op == "undo") {
                app.undo();
            } else if (op == "redo") {
                app.redo();
            } else if (op == "export") {
                const project::ExportSettings& e = document.project().exports;
                if (c.contains("mesh")) exportMesh(document, resolve(c["mesh"]));
                if (c.contains("report")) writeJsonFile(resolve(c["report"]), studioReport(document));
                const int angles = c.value("angles", e.turntableAngles);
                if (angles < 1 || angles > project::kMaxTurntableAngles)
                    throw Error(context + ": angles must be 1 to " + std::to_string(project::kMaxTurntableAngles));
                if (c.contains("turntable"))
                    writeTurntable(app, resolve(c["turntable"]), angles, e.imageWidth, e.imageHeight);
                if (c.contains("sheet"))
                    writePng(resolve(c["sheet"]), variantSheet(app, e.imageWidth / 2, e.imageHeight / 2));
            } else if (op == "growth") {
                std::optional<project::MeshSource> mesh;
                if (c.contains("mesh")) mesh = project::MeshSource{resolve(c["mesh"]), c.value("scale", 1.0)};
                std::optional<project::GrowthAges> ages;
                if (c.contains("from")) ages = project::GrowthAges{c["from"].get<double>(), c.value("to", 12.0)};
                run(document::startGrowth(mesh, c.contains("landmarks") ? resolve(c["landmarks"]) : std::string(),
                                c.contains("weights") ? resolve(c["weights"]) : std::string(), ages));
            } else if (op == "auto_weights") {
                growth::AutoWeightOptions o;
                o.radiusMm = c.at("radius").get<double>();
                o.falloff = growth::parseFalloff(c.value("falloff", "wendland"), context + ": falloff");
                o.linearPrecision = c.value("linear_precision", false);
                o.expansionShare = c.value("expansion_share", 0.0);
                run(document::automaticGrowthWeights(o));
            } else if (op == "age") {
                const project::GrowthAges now = document.project().growth.value_or(project::GrowthPart{}).ages;
                run(document::setGrowthAges({c.value("from", now.from), c.at("to").get<double>()}));
            } else if (op == "paint") {
                const project::GrowthPart& g = document.project().growth.value();
                const std::string landmark = c.at("landmark").get<std::string>();
                const growth::GrowthLandmark* l = g.landmarks.find(landmark);
                if (!l) throw Error("no growth landmark '" + landmark + "'");
                growth::BrushDab dab;
                dab.center = c.contains("at")
                                 ? vec3Of(c["at"], context + ": at")
                                 : document.growthSkull().mesh().positions[static_cast<std::size_t>(l->vertex)];
                dab.radiusMm = c.value("radius", 10.0);
                dab.strength = c.value("strength", 0.5);
                const std::string mode = c.value("mode", "add");
                dab.mode = mode == "subtract" ? growth::BrushMode::Subtract
                           : mode == "smooth" ? growth::BrushMode::Smooth
                           : mode == "erase"  ? growth::BrushMode::Erase
                                              : growth::BrushMode::Add;
                run(document::paintWeights(landmark,
                                 c.value("layer", "shift") == "expansion" ? document::WeightLayer::Expansion : document::WeightLayer::Shift,
                                 dab));
            } else if (op == "growth_view") {
                auto& s = StepPanels::state(app);  // StudioApp::PanelState
                const std::string colouring = c.value("colouring", "influence");
                s.colouring = colouring == "bone"    ? GrowthColouring::Bone
                              : colouring == "layer" ? GrowthColouring::ActiveLayer
                                                     : GrowthColouring::Influence;
                if (c.contains("landmark")) s.growthLandmark = c["landmark"].get<std::string>();
                s.growthLayer = c.value("layer", "shift") == "expansion" ? 0 : 1;
                s.growthTool = c.value("tool", "picker") == "krayola" ? 1 : 0;
                s.showInterpenetration = c.value("interpenetration", true);
                app.viewOptions().growthOverlay = c.value("overlay", true);
                app.viewOptions().growthVectors = c.value("vectors", true);
                app.invalidateView();
            } else if (op == "check_interpenetration") {
                StepPanels::checkInterpenetration(app);
                const growth::InterpenetrationReport& r = document.growthInterpenetration();
                if (options.verbose)
                    std::printf("  interpenetration: %zu crossing face pairs, %zu crossed vertices\n",
                                r.facePairs.size(), r.crossedVertices.size());
            } else if (op == "move_landmark") {
                const project::GrowthPart& g = document.project().growth.value();
                const std::string name = c.at("name").get<std::string>();
                const growth::GrowthLandmark* l = g.landmarks.find(name);
                if (!l) throw Error("no growth landmark '" + name + "'");
                const double age = c.value("age", g.ages.to);
                run(document::setLandmarkPosition(name, age,
                                        growth::positionAt(*l, age, g.landmarks.interpolation) +
                                            vec3Of(c.at("offset"), context + ": offset")));
            } else if (op == "use_grown_skull") {
                run(document::useGrownSkull());
            } else if (op == "render") {
                const bool growthView = c.contains("step") && c["step"].is_string() && c["step"] == "growth";
                const int step = growthView ? 0 : c.value("step", 0);
                const int current = document.project().steps.current;
                const bool wasGrowth = app.growthWorkspace();
                if (c.contains("step")) app.setGrowthWorkspace(growthView);  // shown only, like the step
                if (step) document.edit().steps.current = step;              // shown only: not recorded, restored below
                if (c.contains("view")) app.lookFrom(render::standardViewNamed(c["view"].get<std::string>()));
                app.invalidateView();
                HeadlessFrameOptions frame;
                frame.width = options.width;
                frame.height = options.height;
                writePng(resolve(c.at("path").get<std::string>()), renderStudioFrame(window, app, frame));
                if (step) {
                    document.edit().steps.current = current;
                    app.invalidateView();
                }
                if (c.contains("step")) app.setGrowthWorkspace(wasGrowth);
            } else if (op == "save") {
                if (!app.save(resolve(c.at("path").get<std::string>()))) throw Error(context + ": " + app.message());
            } else {
                throw Error(context +
                            ": unknown op (clear_dowels, place_from_case, place_automatically, place, step, fit, sculpt, variant, "
                            "method, cylinder_outline, "
                            "undo, redo, export, growth, auto_weights, age, paint, growth_view, "
                            "move_landmark, check_interpenetration, use_grown_skull, render, save)");
            }
        } catch (const Json::exception& e) {
            throw Error(context + ": " + e.what());
        } catch (const std::bad_alloc&) {
            throw Error(context + ": not enough memory");
        } catch (const Error& e) {
            const std::string what = e.what();
            throw Error(what.rfind(path, 0) == 0 ? what : context + ": " + what);
        }
        if (options.verbose) std::printf("%s: ok\n", context.c_str());
    }
}

}  // namespace likeness::studio

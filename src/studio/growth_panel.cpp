// The Growth workspace (seed 002, "Craniofacial Growth"), a tab beside the seven steps: start it on a skull;
// the Landmark Picker (a click picks the nearest vertex through the camera ray and the skull's raycast scene,
// name it, type or drag its position at the age shown; its growth vector is an arrow); Krayola (paint the
// active landmark's expansion or shift layer under the mouse, the layer's colour ramp or every landmark's
// influence on the mesh, automatic weights); the age slider grows the skull live, the grown skull overlaps
// the initial one, and interpenetrations (checked on the background job) show in red. The grown skull can
// become the project's skull for the reconstruction.
#include <cmath>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/error.h"
#include "document/growth_colours.h"
#include "document/growth_commands.h"
#include "growth/growth_landmark.h"
#include "project/project_file.h"
#include "studio/growth_scene.h"
#include "studio/pick_ray.h"
#include "studio/step_panels.h"

namespace likeness::studio {
namespace {

const growth::GrowthLandmark* activeLandmark(const project::GrowthPart& g, const std::string& name) {
    for (const growth::GrowthLandmark& l : g.landmarks.landmarks)
        if (l.name == name) return &l;
    return nullptr;
}

std::string freeName(const project::GrowthPart& g) {
    for (std::size_t k = g.landmarks.landmarks.size() + 1;; ++k) {
        const std::string name = "landmark-" + std::to_string(k);
        if (!g.landmarks.find(name)) return name;
    }
}

// The point of the mesh to grow under a hit on the shown mesh (the same face, same barycentrics).
Vec3 pointOn(const mesh::TriangleMesh& m, const raycast::Hit& hit) {
    const Vec3i& f = m.faces[static_cast<std::size_t>(hit.face)];
    const double u = hit.barycentric.x(), v = hit.barycentric.y();
    return (1 - u - v) * m.positions[static_cast<std::size_t>(f[0])] + u * m.positions[static_cast<std::size_t>(f[1])] +
           v * m.positions[static_cast<std::size_t>(f[2])];
}

// `s`: the app's panel state (StudioApp::PanelState, which only StepPanels may name).
template <typename State>
void drawStart(StudioApp& app, State& s) {
    ImGui::TextWrapped(
        "Grow a skull forwards or backwards in time (seed 002): mark growth landmarks, give their positions at "
        "another age, paint or compute their weights, and watch the skull grow.");
    ImGui::Checkbox("Grow another mesh than the project's skull", &s.growthOwnMesh);
    if (s.growthOwnMesh) {
        ImGui::InputTextWithHint("Mesh", "skull.ply", &s.growthMeshPath);
        ImGui::InputFloat("Scale to mm", &s.growthMeshScale, 0, 0, "%g");
    }
    ImGui::InputTextWithHint("Landmarks", "optional likeness-growth-landmarks/1", &s.growthLandmarksPath);
    ImGui::InputTextWithHint("Weights", "optional likeness-growth-weights/1", &s.growthWeightsPath);
    if (ImGui::Button("Start the Growth workspace", ImVec2(-1, 0))) {
        std::optional<project::MeshSource> mesh;
        if (s.growthOwnMesh) mesh = project::MeshSource{project::absolutePath(s.growthMeshPath), s.growthMeshScale};
        app.execute(document::startGrowth(mesh, s.growthLandmarksPath, s.growthWeightsPath));
    }
}

}  // namespace

void StepPanels::drawGrowth(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    const project::Project& p = document.project();
    ViewOptions& view = app.viewOptions();
    if (!p.growth) {
        drawStart(app, s);
        return;
    }
    const project::GrowthPart& g = *p.growth;
    if (!activeLandmark(g, s.growthLandmark))
        s.growthLandmark = g.landmarks.landmarks.empty() ? std::string() : g.landmarks.landmarks.front().name;
    view.growthLandmark = s.growthLandmark;

    try {
        const mesh::TriangleMesh& initial = document.growthSkull().mesh();
        const document::GrownSkull& grown = document.grownSkull();
        ImGui::TextWrapped("%s: %zu vertices, %zu growth landmarks; grown in %.1f ms",
                           g.mesh ? g.mesh->path.c_str() : "the project's skull", initial.vertexCount(),
                           g.landmarks.landmarks.size(), grown.growMs);
    } catch (const Error& e) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "%s", e.what());
        return;
    }

    section("Age");
    if (!ImGui::IsAnyItemActive()) {
        s.ageFrom = static_cast<float>(g.ages.from);
        s.ageTo = static_cast<float>(g.ages.to);
    }
    bool aged = ImGui::InputFloat("From (years)", &s.ageFrom, 0.5f, 1.0f, "%.1f");
    if (ImGui::IsItemActivated()) nextDrag(app);
    aged |= ImGui::SliderFloat("Age shown", &s.ageTo, 0.0f, 25.0f, "%.1f years");
    if (ImGui::IsItemActivated()) nextDrag(app);
    if (aged) app.execute(document::setGrowthAges({s.ageFrom, s.ageTo}, drag(app)));

    section("Tool");
    ImGui::RadioButton("Landmark Picker", &s.growthTool, 0);
    ImGui::SameLine();
    ImGui::RadioButton("Krayola", &s.growthTool, 1);

    section("Growth landmarks");
    if (ImGui::BeginChild("growth-landmarks", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 7), true)) {
        for (std::size_t i = 0; i < g.landmarks.landmarks.size(); ++i) {
            const growth::GrowthLandmark& l = g.landmarks.landmarks[i];
            const mesh::Rgb8 c = document::landmarkColour(i);
            ImGui::ColorButton(("##colour" + std::to_string(i)).c_str(),
                               ImVec4(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1), ImGuiColorEditFlags_NoTooltip,
                               ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
            ImGui::SameLine();
            const Vec3 delta = growth::growthVector(l, g.ages.from, g.ages.to, g.landmarks.interpolation);
            const std::string label = l.name + "  (vertex " + std::to_string(l.vertex) + ", |dl| " +
                                      std::to_string(delta.norm()).substr(0, 4) + " mm)##" + std::to_string(i);
            if (ImGui::Selectable(label.c_str(), s.growthLandmark == l.name)) {
                s.growthLandmark = l.name;
                s.renameTo = l.name;
            }
        }
    }
    ImGui::EndChild();
    if (s.growthTool == 0) {
        ImGui::TextWrapped(
            "Click on the skull to add a landmark at the nearest vertex; drag an arrow's tip to "
            "move the landmark at the age shown.");
        ImGui::InputTextWithHint("Next name", freeName(g).c_str(), &s.newLandmark);
    }
    if (const growth::GrowthLandmark* l = activeLandmark(g, s.growthLandmark)) {
        if (s.renameFor != l->name) s.renameTo = s.renameFor = l->name;
        ImGui::InputText("Name", &s.renameTo);
        ImGui::SameLine();
        if (ImGui::Button("Rename") && app.execute(document::renameGrowthLandmark(l->name, s.renameTo)))
            s.growthLandmark = s.renameTo;
        const Vec3 at = growth::positionAt(*l, g.ages.to, g.landmarks.interpolation);
        if (!ImGui::IsAnyItemActive())
            for (int k = 0; k < 3; ++k) s.keyPosition[k] = static_cast<float>(at[k]);
        ImGui::InputFloat3("At the age shown (mm)", s.keyPosition, "%.2f");
        if (ImGui::Button("Set the position at this age"))
            app.execute(document::setLandmarkPosition(l->name, g.ages.to,
                                                      Vec3(s.keyPosition[0], s.keyPosition[1], s.keyPosition[2])));
        ImGui::SameLine();
        if (ImGui::Button("Remove landmark")) app.execute(document::removeGrowthLandmark(l->name));
        std::string keys;
        for (const growth::Keyframe& k : l->keyframes)
            keys += (keys.empty() ? "" : ", ") + std::to_string(k.age).substr(0, 4);
        ImGui::TextDisabled("Keyframes at %s years", keys.c_str());
    }

    if (s.growthTool == 1) {
        section("Krayola");
        ImGui::RadioButton("Expansion", &s.growthLayer, 0);
        ImGui::SameLine();
        ImGui::RadioButton("Shift", &s.growthLayer, 1);
        ImGui::Combo("Brush", &s.brushMode, "add\0subtract\0smooth\0erase\0flood\0");
        ImGui::Combo("Falloff", &s.brushFalloff, "constant\0linear\0smooth\0");
        ImGui::SliderFloat("Radius (mm)", &s.brushRadius, 1.0f, 60.0f, "%.1f");
        ImGui::SliderFloat(s.brushMode == 4 ? "Weight" : "Strength", &s.brushStrength, 0.0f, 1.0f, "%.2f");
        if (s.brushMode == 4 && !s.growthLandmark.empty() &&
            ImGui::Button(("Flood the " + std::string(s.growthLayer ? "shift" : "expansion") + " layer").c_str()))
            app.execute(document::floodWeights(s.growthLandmark, static_cast<document::WeightLayer>(s.growthLayer),
                                               s.brushStrength));
        if (s.brushMode != 4) ImGui::TextDisabled("Left drag on the skull paints the active landmark's layer");

        section("Automatic weights");
        ImGui::SliderFloat("Falloff radius (mm)", &s.autoRadius, 5.0f, 200.0f, "%.0f");
        ImGui::Combo("Falloff##auto", &s.autoFalloff, "wendland\0smooth\0linear\0gaussian\0inverse\0");
        ImGui::Checkbox("Linear precision (moving least squares)", &s.linearPrecision);
        ImGui::SliderFloat("Expansion share", &s.expansionShare, 0.0f, 1.0f, "%.2f");
        if (ImGui::Button("Compute automatic weights", ImVec2(-1, 0))) {
            growth::AutoWeightOptions o;
            o.radiusMm = s.autoRadius;
            o.falloff = static_cast<growth::Falloff>(s.autoFalloff);
            o.linearPrecision = s.linearPrecision;
            o.expansionShare = s.expansionShare;
            app.execute(document::automaticGrowthWeights(o));
        }
    }

    section("View");
    int colouring = static_cast<int>(s.colouring);
    bool changed = ImGui::RadioButton("Bone", &colouring, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("Active layer", &colouring, 1);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("Influence", &colouring, 2);
    changed |= ImGui::Checkbox("Grown skull", &view.growthGrown);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("over the initial one", &view.growthOverlay);
    ImGui::SameLine();
    ImGui::Checkbox("Growth vectors", &view.growthVectors);
    changed |= ImGui::Checkbox("Interpenetrations in red", &s.showInterpenetration);
    changed |= ImGui::Checkbox("Wireframe", &view.wireframe);
    s.colouring = static_cast<GrowthColouring>(colouring);
    if (changed || (s.colouring == GrowthColouring::ActiveLayer && view.growthLandmark != s.growthLandmark))
        app.invalidateView();
    viewButtons(app);

    section("Interpenetration");
    if (ImGui::Button("Check interpenetration")) checkInterpenetration(app);
    if (document.interpenetrationCurrent()) {
        const growth::InterpenetrationReport& r = document.growthInterpenetration();
        if (r.clean())
            ImGui::TextColored(ImVec4(0.6f, 0.9f, 0.6f, 1), "Growing added no interpenetration");
        else
            ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "%zu crossing face pairs, %zu crossed vertices (red)",
                               r.facePairs.size(), r.crossedVertices.size());
    } else {
        ImGui::TextDisabled("Not checked for this growth");
    }

    section("Reconstruction");
    if (ImGui::Button("Use the grown skull for the reconstruction", ImVec2(-1, 0)))
        app.execute(document::useGrownSkull());
    if (g.originalSkull) ImGui::TextDisabled("Original skull: %s", g.originalSkull->mesh.path.c_str());
}

void StepPanels::growthMeshes(StudioApp& app, ViewMeshes& meshes) {
    const StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    const project::GrowthPart& g = *document.project().growth;
    const ViewOptions& view = app.viewOptions();
    auto initial = std::make_shared<mesh::TriangleMesh>(document.growthSkull().mesh());
    auto grown = std::make_shared<mesh::TriangleMesh>(document.grownSkull().mesh);
    std::vector<mesh::Rgb8> colours;
    const growth::LandmarkWeights* active = g.layers.weights.find(s.growthLandmark);
    if (s.colouring == GrowthColouring::ActiveLayer && active)
        colours = document::layerColours(s.growthLayer == 0 ? active->expansion : active->shift);
    else if (s.colouring == GrowthColouring::Influence && !g.layers.weights.layers.empty())
        colours = document::influenceColours(g.layers.weights);
    if (colours.size() != initial->vertexCount()) colours.clear();

    std::vector<int> red;
    if (s.showInterpenetration && document.interpenetrationCurrent()) {
        const growth::InterpenetrationReport& r = document.growthInterpenetration();
        for (int f : r.faces)
            for (int k = 0; k < 3; ++k) red.push_back(grown->faces[static_cast<std::size_t>(f)][k]);
        red.insert(red.end(), r.crossedVertices.begin(), r.crossedVertices.end());
    }
    meshes.initialColours = meshes.grownColours = false;
    if (view.growthOverlay) {
        if (!colours.empty()) initial->colors = std::move(colours), meshes.initialColours = true;
        if (!red.empty()) grown->colors.assign(grown->vertexCount(), kGrownOverlayColour), meshes.grownColours = true;
    } else if (!colours.empty() || !red.empty()) {
        grown->colors =
            colours.empty() ? std::vector<mesh::Rgb8>(grown->vertexCount(), document::kUnweightedColour) : colours;
        meshes.grownColours = true;
    }
    for (int v : red) grown->colors[static_cast<std::size_t>(v)] = kInterpenetrationColour;
    meshes.initial = std::move(initial);
    meshes.grown = std::move(grown);
}

void StepPanels::checkInterpenetration(StudioApp& app) {
    if (app.job_.running()) return;
    document::Document* document = &app.document();
    app.job_.start("Checking interpenetration", [document](const BackgroundJob::Progress& progress) {
        progress(0.1, "casting every edge of the grown skull through it");
        document->growthInterpenetration();
    });
    if (!app.interactive_) {
        app.finishBackgroundWork();
        app.invalidateView();
    }
}

void StepPanels::growthMouse(StudioApp& app, const Vec2& pixel) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    if (!document.project().growth) return;
    const project::GrowthPart& g = *document.project().growth;
    const bool clicked = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
    const bool dragging = ImGui::IsMouseDragging(ImGuiMouseButton_Left);
    if (!clicked && !dragging) return;
    const raycast::Ray ray = pickRay(app.camera(), pixel);
    const bool overlay = app.viewOptions().growthOverlay;
    const mesh::TriangleMesh& initial = document.growthSkull().mesh();
    const mesh::TriangleMesh& shown = overlay ? initial : document.grownSkull().mesh;
    const raycast::Hit hit = (overlay ? document.growthSkull().scene() : document.grownScene()).intersect(ray);

    if (s.growthTool == 0) {
        if (clicked) {
            nextDrag(app);
            // An arrow's tip (the landmark at the age shown) within 10 px is picked for dragging.
            s.draggingTip = false;
            double best = 10.0 * ImGui::GetIO().DisplayFramebufferScale.x;
            for (const growth::GrowthLandmark& l : g.landmarks.landmarks) {
                const double d =
                    (app.camera().project(growth::positionAt(l, g.ages.to, g.landmarks.interpolation)) - pixel).norm();
                if (d < best) best = d, s.growthLandmark = l.name, s.draggingTip = true;
            }
            if (s.draggingTip || !hit.hit) return;
            const int vertex = document::nearestVertex(shown, hit);
            for (const growth::GrowthLandmark& l : g.landmarks.landmarks)
                if (l.vertex == vertex) {
                    s.growthLandmark = l.name;
                    return;
                }
            const std::string name = s.newLandmark.empty() ? freeName(g) : s.newLandmark;
            if (app.execute(document::addGrowthLandmark(name, vertex))) {
                s.growthLandmark = s.renameTo = name;
                s.newLandmark.clear();
            }
            return;
        }
        const growth::GrowthLandmark* l = activeLandmark(g, s.growthLandmark);
        if (!s.draggingTip || !l) return;
        // The tip follows the mouse in the plane facing the camera through it.
        const Vec3 tip = growth::positionAt(*l, g.ages.to, g.landmarks.interpolation);
        const Vec3 forward = (app.camera().target() - app.camera().eye()).normalized();
        const double along = ray.direction.dot(forward);
        if (std::abs(along) < 1e-9) return;
        const Vec3 moved = ray.origin + ((tip - ray.origin).dot(forward) / along) * ray.direction;
        app.execute(document::setLandmarkPosition(l->name, g.ages.to, moved, drag(app)));
        return;
    }

    if (s.brushMode == 4 || s.growthLandmark.empty() || !hit.hit) return;  // flood is the panel's button
    if (clicked) nextDrag(app);
    const ImVec2 delta = ImGui::GetIO().MouseDelta;
    if (!clicked && delta.x == 0 && delta.y == 0) return;
    growth::BrushDab dab;
    dab.center = overlay ? hit.point : pointOn(initial, hit);
    dab.radiusMm = s.brushRadius;
    dab.strength = s.brushStrength;
    dab.mode = static_cast<growth::BrushMode>(s.brushMode);
    dab.falloff = static_cast<growth::BrushFalloff>(s.brushFalloff);
    app.execute(
        document::paintWeights(s.growthLandmark, static_cast<document::WeightLayer>(s.growthLayer), dab, drag(app)));
}

}  // namespace likeness::studio

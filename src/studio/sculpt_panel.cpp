// Step 4, Sculpt (seed 002, Fig. 8): the control net of a chosen level over the face; a click selects the
// control point nearest the cursor on screen, a drag moves it (and, with a radius, its neighbours by the
// soft-selection weights) in the plane facing the camera; "refine" makes a finer level around it.
#include <imgui.h>

#include "spline/control_net.h"
#include "document/sculpt_commands.h"
#include "studio/pick_ray.h"
#include "studio/step_panels.h"

namespace likeness::studio {
namespace {

// The point where the ray through `pixel` meets the plane through `anchor` facing the camera.
Vec3 onViewPlane(const render::Camera& camera, const Vec2& pixel, const Vec3& anchor) {
    const raycast::Ray ray = pickRay(camera, pixel);
    const Vec3 normal = (camera.eye() - camera.target()).normalized();
    const double denom = ray.direction.dot(normal);
    if (std::abs(denom) < 1e-9) return anchor;
    return ray.origin + ((anchor - ray.origin).dot(normal) / denom) * ray.direction;
}

}  // namespace

void StepPanels::drawSculpt(StudioApp& app) {
    StudioApp::PanelState& s = state(app);
    document::Document& document = app.document();
    if (!faceShown(app)) {
        ImGui::TextDisabled("Fitting...");
        return;
    }
    if (document.project().plan.method != methods::Method::HSpline) {
        ImGui::TextWrapped("The %s method's face is a mesh without control points: sculpting edits the H-spline "
                           "face (choose it in step 3, Fit). Edits made there are kept.",
                           methods::methodName(document.project().plan.method));
        app.viewOptions().netLevel.reset();
        doneButton(app, 4, "");
        return;
    }
    const document::Face& face = document.activeFace();
    const int levels = face.surface.levelCount();
    s.level = std::clamp(s.level, 0, levels - 1);
    ImGui::TextWrapped(
        "Click a control point of the level, drag it to reshape the face. Finer levels ride along "
        "when coarser ones move.");
    if (ImGui::SliderInt("Level", &s.level, 0, levels - 1)) s.point.reset();
    ImGui::SliderFloat("Soft radius (mm)", &s.radius, 0.0f, 40.0f, "%.1f");
    app.viewOptions().netLevel = s.level;
    const spline::ControlNet net = spline::controlNet(face.surface, s.level);
    ImGui::Text("Level %d: %zu control points", s.level, net.points.size());
    if (s.point && *s.point < static_cast<int>(net.points.size())) {
        const std::array<int, 2> ij = net.logical[*s.point];
        ImGui::Text("Selected (%d, %d)", ij[0], ij[1]);
        const Vec3 up = document.project().orientation ? document.project().orientation->up : Vec3::UnitY();
        const Vec3 front = document.project().orientation ? document.project().orientation->front : Vec3::UnitZ();
        if (ImGui::Button("Out 1 mm")) app.execute(document::moveControlPoints(s.level, ij, front, s.radius));
        ImGui::SameLine();
        if (ImGui::Button("In 1 mm")) app.execute(document::moveControlPoints(s.level, ij, -front, s.radius));
        ImGui::SameLine();
        if (ImGui::Button("Up 1 mm")) app.execute(document::moveControlPoints(s.level, ij, up, s.radius));
        ImGui::SameLine();
        if (ImGui::Button("Down 1 mm")) app.execute(document::moveControlPoints(s.level, ij, -up, s.radius));
        // Refine the knot cells around the point (the four it touches) into the next level.
        if (ImGui::Button("Refine the region around it")) {
            std::vector<project::CellIndex> cells;
            const spline::SurfaceDomain& d = face.surface.domain(s.level);
            for (int cu = ij[0] - 2; cu <= ij[0] + 1; ++cu)
                for (int cv = ij[1] - 2; cv <= ij[1] + 1; ++cv)
                    if (cu >= 0 && cv >= 0 && cu < d.cellsU && cv < d.cellsV) cells.push_back({cu, cv});
            app.execute(document::refineRegion(s.level, cells));
        }
        app.viewOptions().selectedPoints = {*s.point};
    } else {
        app.viewOptions().selectedPoints.clear();
    }
    doneButton(app, 4, "");
}

void StepPanels::sculptMouse(StudioApp& app, const Vec2& pixel) {
    StudioApp::PanelState& s = state(app);
    if (!faceShown(app)) return;
    const document::Face& face = app.document().activeFace();
    if (s.level >= face.surface.levelCount()) return;
    const spline::ControlNet net = spline::controlNet(face.surface, s.level);
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        s.point.reset();
        double best = 12.0 * ImGui::GetIO().DisplayFramebufferScale.x;
        for (std::size_t k = 0; k < net.points.size(); ++k) {
            const double d = (app.camera().project(net.points[k]) - pixel).norm();
            if (d < best) best = d, s.point = static_cast<int>(k);
        }
        s.lastPixel = pixel;
        nextDrag(app);
        return;
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && s.point && *s.point < static_cast<int>(net.points.size()) &&
        (pixel - s.lastPixel).norm() >= 1.0) {
        const Vec3 anchor = net.points[*s.point];
        const Vec3 delta = onViewPlane(app.camera(), pixel, anchor) - onViewPlane(app.camera(), s.lastPixel, anchor);
        if (app.execute(document::moveControlPoints(s.level, net.logical[*s.point], delta, s.radius, drag(app))))
            s.lastPixel = pixel;
    }
}

}  // namespace likeness::studio

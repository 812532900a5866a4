#pragma once
// The viewer of a scene: an eye orbiting a target, perspective or orthographic, over a viewport of pixels.
// Pixel coordinates run x right and y down from the image's top-left corner; pixel (i, j) covers
// [i, i+1) × [j, j+1), so its centre is (i + 0.5, j + 0.5), and they match captured images row for row.
// Picking goes through rayThrough(), whose plain ray the caller casts (the studio on likeness::raycast), never
// through GL read-back.

#include <glm/glm.hpp>

#include "core/types.h"
#include "mesh/triangle_mesh.h"
#include "render/standard_view.h"

namespace likeness::render {

// The points origin + t * direction, tNear <= t <= tFar, seen at one pixel: plain data, for a ray caster.
struct ViewRay {
    Vec3 origin = Vec3::Zero();      // on the near plane, mm
    Vec3 direction = Vec3::UnitZ();  // unit, away from the eye
    double tNear = 0.0;
    double tFar = 0.0;  // at the far plane, mm
};

class Camera {
  public:
    // ==== viewport and lens ====

    // Image size in pixels (>= 1 each).
    void setViewport(int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }
    // Vertical field of view of the perspective lens, degrees in (0, 170); default 30.
    void setFieldOfView(double degrees);
    double fieldOfView() const { return fovDeg_; }
    // Orthographic: parallel rays, the scale of the perspective lens at the target's depth (toggling keeps
    // the target's size on screen).
    void setOrthographic(bool orthographic) { orthographic_ = orthographic; }
    bool orthographic() const { return orthographic_; }

    // ==== placement ====

    // Looks from a standard view of `frame`, keeping the target and distance; `frame.up` becomes the axis
    // that orbit() turns about.
    void lookFrom(StandardView view, const AnatomicalFrame& frame = {});
    // Centres `box` and moves the eye along the current direction until the whole box fits the viewport
    // with `margin` (1.05: 5 % to spare) in the current projection; also sets the depth range to cover it.
    // Call after lookFrom() and setOrthographic().
    void fit(const mesh::AxisBox& box, double margin = 1.05);
    // Turns the eye about the target: `yawDeg` about the orbit axis, then `pitchDeg` about the image's
    // horizontal (positive raises the eye). Pitch stops 1° short of the poles.
    void orbit(double yawDeg, double pitchDeg);
    // Moves eye and target together so that what lies at the target's depth follows a drag of (dx, dy) pixels.
    void pan(double dxPixels, double dyPixels);
    // Moves the eye towards the target by `factor` (> 1 closer, < 1 farther).
    void zoom(double factor);

    Vec3 target() const { return target_; }
    Vec3 eye() const { return target_ + distance_ * toEye_; }
    Vec3 up() const { return up_; }
    double distance() const { return distance_; }

    // ==== matrices and pixels ====

    // World (mm) to eye coordinates, and eye to clip coordinates (GL conventions, depth -1..1).
    glm::dmat4 view() const;
    glm::dmat4 projection() const;
    // The pixel where `world` appears (pixel coordinates above; outside the viewport when off screen).
    Vec2 project(const Vec3& world) const;
    // The ray of points seen at `pixel`: from the near plane, unit direction away from the eye, tFar at
    // the far plane (mm). For picking (the studio casts it on a raycast::RayScene).
    ViewRay rayThrough(const Vec2& pixel) const;

  private:
    int width_ = 1280, height_ = 800;
    double fovDeg_ = 30.0;
    bool orthographic_ = false;
    Vec3 target_ = Vec3::Zero();
    Vec3 toEye_ = Vec3::UnitZ();  // unit, from the target to the eye
    Vec3 up_ = Vec3::UnitY();     // unit, orthogonal to toEye_
    Vec3 orbitAxis_ = Vec3::UnitY();
    double distance_ = 500.0;     // mm
    double depthRadius_ = 150.0;  // mm: half the depth range kept around the target
};

}  // namespace likeness::render

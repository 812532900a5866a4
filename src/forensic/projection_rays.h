#pragma once
// The view rays of a skull's front, side and inferior projections (seed 000, section III.A), cast one at a
// time in an anatomical frame: the back-projection of the image point (x, y) of the front projection is the
// first bone hit by a ray along −Z at (x, y), and so on for the other views (SkullProjection samples the same
// rays per pixel). The automatic landmark rules and the Frankfurt estimate work with these rays.

#include <functional>
#include <optional>

#include "core/types.h"
#include "forensic/skull_model.h"
#include "forensic/skull_projection.h"
#include "mesh/triangle_mesh.h"

namespace likeness::forensic {

class ProjectionRays {
  public:
    // The skull seen in `frame` (local = frame.toLocal(skull point); +X the subject's left, +Y up, +Z
    // anterior). Keeps a reference to `skull`; computes the local bounding box of its vertices: O(V).
    ProjectionRays(const SkullModel& skull, const AnatomicalFrame& frame);

    const SkullModel& skull() const { return skull_; }
    const AnatomicalFrame& frame() const { return frame_; }
    // The skull's vertices' bounding box in the frame, mm.
    const mesh::AxisBox& box() const { return box_; }

    // The first hit (local point) of the local ray origin + t·dir whose point satisfies `accept` (any hit
    // when it is empty); nothing when no hit does.
    std::optional<Vec3> cast(const Vec3& origin, const Vec3& dir,
                             const std::function<bool(const Vec3&)>& accept = {}) const;
    // The front projection at (x, y): a ray along −Z from in front of the skull.
    std::optional<Vec3> front(double x, double y) const;
    // The side projection of side s (+1 the subject's left, −1 the right) at height y and depth z: a ray
    // along −s·X from outside that side; s·x of the hit is its lateral offset.
    std::optional<Vec3> lateral(int s, double y, double z, const std::function<bool(const Vec3&)>& accept = {}) const;
    // The inferior projection at (x, z): a ray along +Y from below the skull.
    std::optional<Vec3> below(double x, double z) const;

  private:
    const SkullModel& skull_;
    AnatomicalFrame frame_;
    mesh::AxisBox box_;
};

}  // namespace likeness::forensic

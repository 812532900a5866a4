// Single view rays of the front, side and inferior projections of seed 000's automatic placement (section
// III.A), cast with the skull's ray scene in skull coordinates and answered in the frame.
#include "forensic/projection_rays.h"

#include <algorithm>
#include <cmath>

namespace likeness::forensic {
namespace {

// How far outside the skull's box a view ray starts, mm: clear of the bone, so that the first hit is the
// bone the view sees (any positive margin would do).
constexpr double kRayStartOutsideMm = 20.0;

}  // namespace

ProjectionRays::ProjectionRays(const SkullModel& skull, const AnatomicalFrame& frame) : skull_(skull), frame_(frame) {
    for (const Vec3& p : skull_.mesh().positions) box_.extend(frame_.toLocal(p));
}

std::optional<Vec3> ProjectionRays::cast(const Vec3& origin, const Vec3& dir,
                                         const std::function<bool(const Vec3&)>& accept) const {
    raycast::Ray ray;
    ray.origin = frame_.toSkull(origin);
    ray.direction = frame_.rotation.transpose() * dir.normalized();
    if (!accept) {
        const raycast::Hit h = skull_.scene().intersect(ray);
        if (!h.hit) return std::nullopt;
        return frame_.toLocal(h.point);
    }
    for (const raycast::Hit& h : skull_.scene().intersectAll(ray)) {
        const Vec3 q = frame_.toLocal(h.point);
        if (accept(q)) return q;
    }
    return std::nullopt;
}

std::optional<Vec3> ProjectionRays::front(double x, double y) const {
    return cast(Vec3(x, y, box_.max.z() + kRayStartOutsideMm), -Vec3::UnitZ());
}

std::optional<Vec3> ProjectionRays::lateral(int s, double y, double z,
                                            const std::function<bool(const Vec3&)>& accept) const {
    const double xo = std::max(std::abs(box_.min.x()), std::abs(box_.max.x())) + kRayStartOutsideMm;
    return cast(Vec3(s * xo, y, z), Vec3(-s, 0, 0), accept);
}

std::optional<Vec3> ProjectionRays::below(double x, double z) const {
    return cast(Vec3(x, box_.min.y() - kRayStartOutsideMm, z), Vec3::UnitY());
}

}  // namespace likeness::forensic

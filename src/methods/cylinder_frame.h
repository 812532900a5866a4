#pragma once
// Where the projection cylinder of seed 001's method stands: a vertical axis through the skull and the
// direction the face looks, giving every point a height and an angle around the axis.

#include <string>

#include "core/anatomical_frame.h"
#include "core/types.h"
#include "forensic/dowel.h"
#include "mesh/triangle_mesh.h"

namespace likeness::methods {

// Cylindrical coordinates about the axis through `origin` along the anatomical up: the angle θ (radians, in
// (-π, π]) is 0 towards anterior and positive towards the subject's left; the height h is mm along up from
// `origin`. `axes` is the skull's anatomical frame with its local origin at `origin`.
struct CylinderFrame {
    AnatomicalFrame axes;
    Vec3 origin = Vec3::Zero();
    // What set up (forensic::DowelOrientation::upFrom, e.g. "upper teeth" on a skull without mandible);
    // empty when the axes were given.
    std::string upFrom;

    // The frame of axis origin `origin` and directions `up`, `anterior` (unit, orthogonal).
    static CylinderFrame fromAxes(const Vec3& origin, const Vec3& up, const Vec3& anterior);
    Vec3 up() const { return axes.up(); }
    Vec3 anterior() const { return axes.anterior(); }
    Vec3 left() const { return axes.left(); }
    Vec3 axisPoint(double h) const { return origin + h * up(); }
    // Unit horizontal direction of angle θ.
    Vec3 radial(double theta) const;
    double height(const Vec3& x) const { return (x - origin).dot(up()); }
    double angle(const Vec3& x) const;
};

// The frame of a skull in anatomical orientation `anatomical` (as anatomicalFrameFromDowels returns; its
// translation is not used): the axis lies in the mid-sagittal plane through `midline`, halfway
// between the skull's front and back, and the origin is at the height of the skull's lowest vertex.
// Precondition: the skull has vertices.
CylinderFrame centredCylinderFrame(const mesh::TriangleMesh& skull, const AnatomicalFrame& anatomical,
                                   const Vec3& midline);

// centredCylinderFrame with the orientation of anatomicalFrameFromDowels and the midline through the mean
// of the named midline dowels and of the bilateral pairs' midpoints; `upFrom` says which rule set up. Throws
// Error when the dowels do not orient the skull (no bilateral pair, or none of the up rules' dowels).
CylinderFrame cylinderFrameFromDowels(const mesh::TriangleMesh& skull, const forensic::DowelSet& dowels);

}  // namespace likeness::methods

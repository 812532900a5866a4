#pragma once
// A skull's anatomical frame, +X the subject's left, +Y up, +Z anterior (the convention of `likeness place
// --frame` and `likeness snapshot`), as a rigid map from skull coordinates: local = rotation × skull +
// translation. The one frame type of the standard views, the projections and automatic landmarks, the
// frame the dowels give, and the cylinder of seed 001's method.

#include "core/types.h"

namespace likeness {

struct AnatomicalFrame {
    Mat3 rotation = Mat3::Identity();  // rows: the skull's left, up and anterior directions (unit, orthogonal)
    Vec3 translation = Vec3::Zero();   // mm

    // The frame with these up and anterior directions (unit, orthogonal; left = up × anterior) whose local
    // origin is the skull point `origin` (mm).
    static AnatomicalFrame fromAxes(const Vec3& up, const Vec3& anterior, const Vec3& origin = Vec3::Zero());
    // The directions of a rotation (anatomical = R × skull): its up and anterior rows normalised, left made
    // again as up × anterior. No translation.
    static AnatomicalFrame fromRotation(const Mat3& skullToAnatomical);

    Vec3 left() const { return rotation.row(0).transpose(); }
    Vec3 up() const { return rotation.row(1).transpose(); }
    Vec3 anterior() const { return rotation.row(2).transpose(); }

    Vec3 toLocal(const Vec3& p) const { return rotation * p + translation; }
    Vec3 toSkull(const Vec3& q) const { return rotation.transpose() * (q - translation); }
};

}  // namespace likeness

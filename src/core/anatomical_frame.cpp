#include "core/anatomical_frame.h"

namespace likeness {

AnatomicalFrame AnatomicalFrame::fromAxes(const Vec3& up, const Vec3& anterior, const Vec3& origin) {
    AnatomicalFrame frame;
    frame.rotation.row(0) = up.cross(anterior).transpose();
    frame.rotation.row(1) = up.transpose();
    frame.rotation.row(2) = anterior.transpose();
    frame.translation = -(frame.rotation * origin);
    return frame;
}

AnatomicalFrame AnatomicalFrame::fromRotation(const Mat3& skullToAnatomical) {
    return fromAxes(skullToAnatomical.row(1).transpose().normalized(),
                    skullToAnatomical.row(2).transpose().normalized());
}

}  // namespace likeness

#include "methods/cylinder_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "forensic/anatomical_frame.h"

namespace likeness::methods {
namespace {

bool hasSuffix(std::string_view s, std::string_view suffix) {
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

CylinderFrame CylinderFrame::fromAxes(const Vec3& origin, const Vec3& up, const Vec3& anterior) {
    CylinderFrame frame;
    frame.axes = AnatomicalFrame::fromAxes(up, anterior, origin);
    frame.origin = origin;
    return frame;
}

Vec3 CylinderFrame::radial(double theta) const {
    return std::cos(theta) * anterior() + std::sin(theta) * left();
}

double CylinderFrame::angle(const Vec3& x) const {
    const Vec3 d = x - origin;
    return std::atan2(d.dot(left()), d.dot(anterior()));
}

CylinderFrame centredCylinderFrame(const mesh::TriangleMesh& skull, const AnatomicalFrame& anatomical,
                                   const Vec3& midline) {
    const Vec3 left = anatomical.left(), up = anatomical.up(), anterior = anatomical.anterior();
    double front = -std::numeric_limits<double>::infinity(), back = -front, bottom = back;
    for (const Vec3& p : skull.positions) {
        front = std::max(front, p.dot(anterior));
        back = std::min(back, p.dot(anterior));
        bottom = std::min(bottom, p.dot(up));
    }
    return CylinderFrame::fromAxes(midline.dot(left) * left + 0.5 * (front + back) * anterior + bottom * up, up,
                                   anterior);
}

CylinderFrame cylinderFrameFromDowels(const mesh::TriangleMesh& skull, const forensic::DowelSet& dowels) {
    const std::optional<forensic::DowelOrientation> R = forensic::orientFromDowels(dowels);
    if (!R)
        throw Error(
            "cylinder method: the dowels do not orient the skull (a -l/-r pair and, for up, a chin and a brow point "
            "such as mental-eminence and glabella, porion and orbitale, a brow point and upper-lip-margin, or "
            "supraglenoid and suborbital are needed)");
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (const forensic::Dowel& d : dowels.dowels) {
        if (d.name.empty()) continue;
        if (hasSuffix(d.name, "-l")) {
            if (const forensic::Dowel* r = dowels.find(d.name.substr(0, d.name.size() - 2) + "-r")) {
                sum += 0.5 * (d.position + r->position);
                ++count;
            }
        } else if (!hasSuffix(d.name, "-r")) {
            sum += d.position;
            ++count;
        }
    }
    CylinderFrame frame = centredCylinderFrame(skull, R->frame, sum / count);  // count >= 1: the frame needed a pair
    frame.upFrom = R->upFrom;
    return frame;
}

}  // namespace likeness::methods

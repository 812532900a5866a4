#include "forensic/cylinder_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "forensic/anatomical_frame.h"

namespace likeness::forensic {
namespace {

bool hasSuffix(std::string_view s, std::string_view suffix) {
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

Vec3 CylinderFrame::radial(double theta) const {
    return std::cos(theta) * anterior + std::sin(theta) * left();
}

double CylinderFrame::angle(const Vec3& x) const {
    const Vec3 d = x - origin;
    return std::atan2(d.dot(left()), d.dot(anterior));
}

CylinderFrame centredCylinderFrame(const mesh::TriangleMesh& skull, const Mat3& anatomical, const Vec3& midline) {
    const Vec3 left = anatomical.row(0).transpose(), up = anatomical.row(1).transpose(),
               anterior = anatomical.row(2).transpose();
    double front = -std::numeric_limits<double>::infinity(), back = -front, bottom = back;
    for (const Vec3& p : skull.positions) {
        front = std::max(front, p.dot(anterior));
        back = std::min(back, p.dot(anterior));
        bottom = std::min(bottom, p.dot(up));
    }
    CylinderFrame frame;
    frame.up = up;
    frame.anterior = anterior;
    frame.origin = midline.dot(left) * left + 0.5 * (front + back) * anterior + bottom * up;
    return frame;
}

CylinderFrame cylinderFrameFromDowels(const mesh::TriangleMesh& skull, const DowelSet& dowels) {
    const std::optional<Mat3> R = anatomicalFrameFromDowels(dowels);
    if (!R)
        throw Error(
            "cylinder method: the dowels do not orient the skull (a -l/-r pair, a brow point such as glabella "
            "and a chin point such as mental-eminence are needed)");
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (const Dowel& d : dowels.dowels) {
        if (d.name.empty()) continue;
        if (hasSuffix(d.name, "-l")) {
            if (const Dowel* r = dowels.find(d.name.substr(0, d.name.size() - 2) + "-r")) {
                sum += 0.5 * (d.position + r->position);
                ++count;
            }
        } else if (!hasSuffix(d.name, "-r")) {
            sum += d.position;
            ++count;
        }
    }
    return centredCylinderFrame(skull, *R, sum / count);  // count >= 1: the frame needed a pair
}

}  // namespace likeness::forensic

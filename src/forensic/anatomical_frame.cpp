#include "forensic/anatomical_frame.h"

#include <array>
#include <string_view>

namespace likeness::forensic {
namespace {

bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// Mean position of the dowels named in `names`; nothing when none is present.
std::optional<Vec3> meanOf(const DowelSet& dowels, const std::array<std::string_view, 4>& names) {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (std::string_view name : names)
        if (const Dowel* d = dowels.find(std::string(name))) {
            sum += d->position;
            ++count;
        }
    if (count == 0) return std::nullopt;
    return sum / count;
}

}  // namespace

std::optional<AnatomicalFrame> anatomicalFrameFromDowels(const DowelSet& dowels) {
    Vec3 left = Vec3::Zero();
    for (const Dowel& d : dowels.dowels)
        if (endsWith(d.name, "-l"))
            if (const Dowel* r = dowels.find(d.name.substr(0, d.name.size() - 2) + "-r"))
                left += d.position - r->position;
    const std::optional<Vec3> brow = meanOf(dowels, {"supraglabella", "glabella", "nasion", "ophryon"});
    const std::optional<Vec3> chin = meanOf(dowels, {"mental-eminence", "beneath-chin", "pogonion", "gnathion"});
    if (left.norm() < 1e-9 || !brow || !chin) return std::nullopt;
    left.normalize();
    Vec3 up = *brow - *chin;
    up -= up.dot(left) * left;
    if (up.norm() < 1e-9) return std::nullopt;
    up.normalize();
    AnatomicalFrame frame;
    frame.rotation.row(0) = left.transpose();
    frame.rotation.row(1) = up.transpose();
    frame.rotation.row(2) = left.cross(up).transpose();
    return frame;
}

}  // namespace likeness::forensic

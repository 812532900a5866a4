// The frame from named dowels. Up comes from the first of kUpRules whose dowels the set has, so that a skull
// without mandible (no chin point), or a catalogue without one, is still oriented. The rules' angles to the
// chin-to-brow axis on the mean skull (mean-skull-skin, its automatic Rhine placement) are in their comments;
// tests/forensic/anatomical_frame_test.cpp checks them.
#include "forensic/anatomical_frame.h"

#include <array>
#include <string_view>

namespace likeness::forensic {
namespace {

using Names = std::array<std::string_view, 4>;

// Up from `lower` to `upper` (a line), or the normal of the plane that holds left and the line from `back`
// to `front` (a horizontal).
struct UpRule {
    std::string_view name;
    bool horizontal;
    Names from, to;  // the line: lower, upper; the horizontal: back, front
};

constexpr Names kBrow{"supraglabella", "glabella", "nasion", "ophryon"};

// In the order tried: the face's vertical, the standard horizontal, then the stand-ins, the closest first.
constexpr std::array<UpRule, 4> kUpRules{{
    // The vertical of the face: Rhine's and Helmer's brow and chin points.
    {"chin", false, {"mental-eminence", "beneath-chin", "pogonion", "gnathion"}, kBrow},
    // The Frankfurt horizontal (porion to orbitale), the standard orientation of the skull (Frankfurt
    // agreement, 1884); its normal leans back from the chin-to-brow axis by the face's prognathism.
    {"Frankfurt", true, {"porion-l", "porion-r", "porion", ""}, {"orbitale-l", "orbitale-r", "orbitale", ""}},
    // The upper face's vertical, brow to the upper teeth (prosthion) or the nose's base: 3.9 degrees from the
    // chin rule's up on the mean skull.
    {"upper teeth", false, {"upper-lip-margin", "mid-philtrum", "upper-lip", "subnasale"}, kBrow},
    // The Frankfurt horizontal's stand-in from Rhine's and Manhein's points: the arch roots just in front of and
    // above the ear openings, the infraorbital rims just below and in front of orbitale: 4.7 degrees from the
    // chin rule's up on the mean skull.
    {"Frankfurt (arch roots)",
     true,
     {"supraglenoid-l", "supraglenoid-r", "root-of-zygoma-l", "root-of-zygoma-r"},
     {"suborbital-l", "suborbital-r", "", ""}},
}};

bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// Mean position of the dowels named in `names`; nothing when none is present.
std::optional<Vec3> meanOf(const DowelSet& dowels, const Names& names) {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (std::string_view name : names)
        if (const Dowel* d = name.empty() ? nullptr : dowels.find(std::string(name))) {
            sum += d->position;
            ++count;
        }
    if (count == 0) return std::nullopt;
    return sum / count;
}

// Up by `rule` orthogonal to the unit `left`, unit; nothing without its dowels or when degenerate.
std::optional<Vec3> upBy(const UpRule& rule, const DowelSet& dowels, const Vec3& left) {
    const std::optional<Vec3> from = meanOf(dowels, rule.from), to = meanOf(dowels, rule.to);
    if (!from || !to) return std::nullopt;
    Vec3 up = rule.horizontal ? Vec3((*to - *from).cross(left)) : Vec3(*to - *from);
    up -= up.dot(left) * left;
    if (up.norm() < 1e-9) return std::nullopt;
    return up.normalized();
}

}  // namespace

std::optional<DowelOrientation> orientFromDowels(const DowelSet& dowels) {
    Vec3 left = Vec3::Zero();
    for (const Dowel& d : dowels.dowels)
        if (endsWith(d.name, "-l"))
            if (const Dowel* r = dowels.find(d.name.substr(0, d.name.size() - 2) + "-r"))
                left += d.position - r->position;
    if (left.norm() < 1e-9) return std::nullopt;
    left.normalize();
    for (const UpRule& rule : kUpRules)
        if (const std::optional<Vec3> up = upBy(rule, dowels, left)) {
            DowelOrientation o;
            o.frame.rotation.row(0) = left.transpose();
            o.frame.rotation.row(1) = up->transpose();
            o.frame.rotation.row(2) = left.cross(*up).transpose();
            o.upFrom = std::string(rule.name);
            return o;
        }
    return std::nullopt;
}

std::optional<AnatomicalFrame> anatomicalFrameFromDowels(const DowelSet& dowels) {
    const std::optional<DowelOrientation> o = orientFromDowels(dowels);
    if (!o) return std::nullopt;
    return o->frame;
}

}  // namespace likeness::forensic

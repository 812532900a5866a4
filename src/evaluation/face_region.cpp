// The face region rule documented in face_region.h.
#include "evaluation/face_region.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/error.h"

namespace likeness::evaluation {
namespace {

// Landmark base names (without -l / -r) of each sub-region group, in FaceSubRegion order.
const std::array<std::vector<std::string_view>, kFaceSubRegionCount> kGroups = {{
    {"supraglabella", "glabella", "frontal-eminence"},
    {"supraorbital", "suborbital", "lateral-orbit"},
    {"nasion", "end-of-nasals"},
    {"inferior-malar", "zygomatic-arch", "supra-m2"},
    {"mid-philtrum", "upper-lip-margin", "lower-lip-margin", "occlusal-line"},
    {"chin-lip-fold", "mental-eminence", "beneath-chin", "sub-m2"},
}};

const std::array<std::string_view, 10> kMidline = {
    "supraglabella",    "glabella",         "nasion",        "end-of-nasals",   "mid-philtrum",
    "upper-lip-margin", "lower-lip-margin", "chin-lip-fold", "mental-eminence", "beneath-chin"};

std::string_view baseName(std::string_view name) {
    if (name.size() > 2 && (name.ends_with("-l") || name.ends_with("-r"))) return name.substr(0, name.size() - 2);
    return name;
}

}  // namespace

std::string_view faceSubRegionName(FaceSubRegion region) {
    static constexpr std::array<std::string_view, kFaceSubRegionCount> kNames = {"forehead", "orbits", "nose",
                                                                                 "cheeks",   "mouth",  "chin"};
    return kNames[static_cast<std::size_t>(region)];
}

const std::vector<std::string>& FaceRegion::requiredLandmarks() {
    static const std::vector<std::string> kRequired = {"supraglabella",   "beneath-chin",   "nasion",
                                                       "supraglenoid-l",  "supraglenoid-r", "zygomatic-arch-l",
                                                       "zygomatic-arch-r"};
    return kRequired;
}

FaceRegion::FaceRegion(std::span<const FaceLandmark> landmarks, const FaceRegionOptions& options,
                       const std::string& context) {
    std::map<std::string, Vec3, std::less<>> byName;
    for (const FaceLandmark& l : landmarks) byName.emplace(l.name, l.position);
    std::string missing;
    for (const std::string& n : requiredLandmarks())
        if (!byName.count(n)) missing += (missing.empty() ? "" : ", ") + n;
    if (!missing.empty()) throw Error(context + ": missing landmarks for the face region: " + missing);
    const auto at = [&](std::string_view n) { return byName.find(n)->second; };

    const Vec3 upRaw = at("supraglabella") - at("beneath-chin");
    if (!(upRaw.norm() > 1e-6)) throw Error(context + ": supraglabella and beneath-chin coincide");
    up_ = upRaw.normalized();
    Vec3 lateralSum = Vec3::Zero();
    for (const auto& [name, left] : byName) {
        if (!name.ends_with("-l")) continue;
        const auto right = byName.find(name.substr(0, name.size() - 2) + "-r");
        if (right == byName.end()) continue;
        const Vec3 d = left - right->second;
        if (d.norm() > 1e-6) lateralSum += d.normalized();
    }
    const Vec3 lateral = lateralSum - lateralSum.dot(up_) * up_;
    if (!(lateral.norm() > 1e-6 * std::max(1.0, lateralSum.norm())))
        throw Error(context + ": the left/right landmark pairs give no lateral direction across the up axis");
    lateral_ = lateral.normalized();
    anterior_ = lateral_.cross(up_);
    const Vec3 glenoid = 0.5 * (at("supraglenoid-l") + at("supraglenoid-r"));
    if (anterior_.dot(at("nasion") - glenoid) < 0.0) {  // a mirrored (left-handed) set: keep the frame right-handed
        anterior_ = -anterior_;
        lateral_ = -lateral_;
    }

    Vec3 mid = Vec3::Zero();
    int midCount = 0;
    for (std::string_view n : kMidline)
        if (const auto it = byName.find(n); it != byName.end()) {
            mid += it->second;
            ++midCount;
        }
    mid /= midCount;  // at least supraglabella, beneath-chin and nasion
    midline_ = lateral_.dot(mid);
    bottom_ = up_.dot(at("beneath-chin")) - options.verticalMargin;
    top_ = up_.dot(at("supraglabella")) + options.verticalMargin;
    back_ = anterior_.dot(glenoid) + options.coronalOffset;
    halfWidth_ = std::max(std::abs(lateral_.dot(at("zygomatic-arch-l")) - midline_),
                          std::abs(lateral_.dot(at("zygomatic-arch-r")) - midline_)) +
                 options.lateralMargin;

    for (const auto& [name, position] : byName) {
        const std::string_view base = baseName(name);
        for (int g = 0; g < kFaceSubRegionCount; ++g)
            if (std::find(kGroups[g].begin(), kGroups[g].end(), base) != kGroups[g].end())
                grouped_.emplace_back(position, static_cast<FaceSubRegion>(g));
    }
}

bool FaceRegion::contains(const Vec3& x) const {
    const double h = up_.dot(x);
    return h >= bottom_ && h <= top_ && anterior_.dot(x) >= back_ && std::abs(lateral_.dot(x) - midline_) <= halfWidth_;
}

std::optional<FaceSubRegion> FaceRegion::subRegion(const Vec3& x) const {
    if (!contains(x) || grouped_.empty()) return std::nullopt;
    const auto nearest = std::min_element(grouped_.begin(), grouped_.end(), [&](const auto& a, const auto& b) {
        return (a.first - x).squaredNorm() < (b.first - x).squaredNorm();
    });
    return nearest->second;
}

std::vector<FaceSubRegion> FaceRegion::subRegions() const {
    std::vector<FaceSubRegion> present;
    for (int g = 0; g < kFaceSubRegionCount; ++g) {
        const auto region = static_cast<FaceSubRegion>(g);
        if (std::any_of(grouped_.begin(), grouped_.end(), [&](const auto& p) { return p.second == region; }))
            present.push_back(region);
    }
    return present;
}

}  // namespace likeness::evaluation

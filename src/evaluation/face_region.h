#pragma once
// The face region of a head surface and its sub-regions, defined from named landmark positions on the
// skull (Rhine's dowel names, with -l / -r for bilateral ones). The rule (all distances in mm):
//
//   frame     up       = unit(supraglabella - beneath-chin);
//             lateral  = mean of unit(X-l - X-r) over the bilateral pairs present, made orthogonal to up
//                        (points to the subject's left);
//             anterior = lateral x up, signed so that nasion lies in front of the supraglenoid midpoint;
//             the midline plane passes through the centroid of the midline landmarks, normal = lateral.
//   region    a point x is in the face when all of
//             - up . x >= up . beneath-chin - verticalMargin and up . x <= up . supraglabella + verticalMargin,
//             - anterior . x >= anterior . (supraglenoid midpoint) + coronalOffset (the coronal plane through
//               the supraglenoid points, moved forward to leave the ears out),
//             - |lateral . (x - midline)| <= the larger zygomatic-arch half-width + lateralMargin.
//   sub-region  the group of the nearest landmark (Euclidean, 3-D) among those that belong to a group:
//             forehead (supraglabella, glabella, frontal-eminence), orbits (supraorbital, suborbital,
//             lateral-orbit), nose (nasion, end-of-nasals), cheeks (inferior-malar, zygomatic-arch, supra-m2),
//             mouth (mid-philtrum, upper-lip-margin, lower-lip-margin, occlusal-line), chin (chin-lip-fold,
//             mental-eminence, beneath-chin, sub-m2). A group without landmarks has no sub-region.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"

namespace likeness::evaluation {

// A named point on the skull, mm (e.g. a dowel's base).
struct FaceLandmark {
    std::string name;
    Vec3 position = Vec3::Zero();
};

enum class FaceSubRegion { Forehead, Orbits, Nose, Cheeks, Mouth, Chin };
inline constexpr int kFaceSubRegionCount = 6;

// "forehead", "orbits", "nose", "cheeks", "mouth", "chin".
std::string_view faceSubRegionName(FaceSubRegion region);

struct FaceRegionOptions {
    double verticalMargin = 15.0;  // mm below beneath-chin and above supraglabella that still count
    double coronalOffset = 10.0;   // mm the back boundary lies in front of the supraglenoid points
    double lateralMargin = 10.0;   // mm beyond the zygomatic arches (the soft tissue over them)
};

class FaceRegion {
  public:
    // The landmarks the rule needs: supraglabella, beneath-chin, nasion, supraglenoid-l/-r, zygomatic-arch-l/-r.
    static const std::vector<std::string>& requiredLandmarks();

    // Builds the frame and bounds. Throws Error("<context>: missing landmarks for the face region: a, b")
    // when a required name is absent, and for a degenerate frame (coincident or collinear landmarks).
    // Unknown names are ignored; a repeated name keeps its first position.
    explicit FaceRegion(std::span<const FaceLandmark> landmarks, const FaceRegionOptions& options = {},
                        const std::string& context = "landmarks");

    // Whether `x` (mm) lies in the face region.
    bool contains(const Vec3& x) const;
    // The sub-region of `x`: nullopt outside the face region.
    std::optional<FaceSubRegion> subRegion(const Vec3& x) const;
    // The sub-regions that have at least one landmark, in enum order.
    std::vector<FaceSubRegion> subRegions() const;

    // The anatomical frame: unit, orthogonal, right-handed (lateral x up = anterior).
    const Vec3& up() const { return up_; }
    const Vec3& lateral() const { return lateral_; }
    const Vec3& anterior() const { return anterior_; }

  private:
    Vec3 up_, lateral_, anterior_;
    double bottom_ = 0.0, top_ = 0.0, back_ = 0.0, midline_ = 0.0, halfWidth_ = 0.0;
    std::vector<std::pair<Vec3, FaceSubRegion>> grouped_;  // landmarks that belong to a sub-region group
};

}  // namespace likeness::evaluation

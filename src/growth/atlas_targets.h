#pragma once
// Growth from ages alone: target landmark positions at a target age from an atlas of distances between
// cephalometric landmarks. Each atlas distance between two of the landmarks is scaled by the atlas's
// ratio mean(toAge) / mean(fromAge); the targets are the smallest displacement of the landmarks (least
// squares over all of them) that gives every such pair exactly its scaled distance. The artist then
// adjusts them.

#include <span>
#include <string>
#include <vector>

#include "growth/growth_atlas.h"
#include "growth/growth_landmark.h"

namespace likeness::growth {

// One atlas distance met by two of the landmarks.
struct AtlasPair {
    std::string measure;      // atlas code, e.g. "ME-N"
    int a = -1, b = -1;       // indices into the landmarks
    double ratio = 1.0;       // atlas mean at toAge / mean at fromAge
    double measuredMm = 0.0;  // |x_a - x_b| at fromAge
    double targetMm = 0.0;    // measuredMm · ratio
    double achievedMm = 0.0;  // |y_a - y_b| of the targets
};

struct AtlasTargetOptions {
    Sex sex = Sex::Male;
    double fromAge = 0.0;  // years, both within the atlas ages
    double toAge = 0.0;
    int maxIterations = 100;
    double toleranceMm = 1e-10;  // on the largest |achieved - target|
};

struct AtlasTargets {
    std::vector<Vec3> positions;  // per landmark: its target (its input position where no pair moves it)
    std::vector<char> driven;     // per landmark: 1 when an atlas pair involves it
    std::vector<AtlasPair> pairs;
    int iterations = 0;
    bool converged = false;
    double maxResidualMm = 0.0;
};

// Which landmark names an atlas landmark matches: its name, and for a bilateral point also
// "<name>-l" / "<name>-r". Distances pair a bilateral point with a midline point on each side and two
// bilateral points on the same side.
// `positions[i]` is the position of the landmark named `names[i]` at fromAge. Minimum-norm Gauss-Newton
// on the distance constraints (y = x + Jᵀλ). Throws Error when no atlas distance joins two landmarks or
// an age is outside the atlas.
AtlasTargets atlasTargets(const GrowthAtlas& atlas, std::span<const std::string> names, std::span<const Vec3> positions,
                          const AtlasTargetOptions& options);

// How one landmark got its growth vector in atlasGrowthVectors.
enum class GrowthSource { Atlas, Keyframes, Similarity };

struct AtlasGrowth {
    std::vector<Vec3> deltas;           // Δl per landmark
    std::vector<GrowthSource> sources;  // per landmark
    AtlasTargets targets;
    double similarityScale = 1.0;  // of the similarity carrying the landmarks the atlas does not name
};

// Δl for every landmark: atlas targets where an atlas pair drives it; otherwise its keyframes when they
// cover both ages; otherwise the least-squares similarity that takes the driven landmarks to their
// targets. `positions` are the landmarks at fromAge (usually their mesh vertices). Throws Error when a
// landmark needs the similarity and fewer than three driven landmarks (not in a line) define it.
AtlasGrowth atlasGrowthVectors(const GrowthAtlas& atlas, std::span<const GrowthLandmark> landmarks,
                               std::span<const Vec3> positions, const AtlasTargetOptions& options,
                               Interpolation interpolation = Interpolation::Linear);

}  // namespace likeness::growth

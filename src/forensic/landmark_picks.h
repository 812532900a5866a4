#pragma once
// A manual landmark placement read off a skull's projections (forensic/skull_projection.h): per landmark the
// view and the image point (u, v) the operator chose, with the frame the projections were made in, so the
// picks back-project to the same bone whatever the automatic orientation does later. The file,
// "likeness-landmark-picks/1":
//   { "format": "likeness-landmark-picks/1", "landmark_set": "rhine", "how": "<how the picks were made>",
//     "frame": { "rotation": [9 numbers, rows], "translation": [x, y, z] },
//     "picks": [ { "name": "nasion", "view": "front", "u": 0.0, "v": 12.5 }, ... ] }

#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "forensic/skull_model.h"
#include "forensic/skull_projection.h"

namespace likeness::forensic {

struct LandmarkPick {
    std::string name;
    ProjectionView view = ProjectionView::Front;
    Vec2 uv = Vec2::Zero();  // image coordinates, mm
};

struct LandmarkPicks {
    std::string landmarkSet;
    std::string how;
    AnatomicalFrame frame;
    std::vector<LandmarkPick> picks;
};

// Throws Error naming `path` and the pick for a malformed file.
LandmarkPicks readLandmarkPicks(const std::string& path);
void writeLandmarkPicks(const std::string& path, const LandmarkPicks& picks);

// The picks back-projected onto the skull: one dowel per pick (base the bone hit, direction the stable skull
// normal of radius `normalRadiusMm`). Throws Error naming `context` and the pick whose ray misses the bone.
DowelSet backProjectPicks(const SkullModel& skull, const LandmarkPicks& picks, const std::string& context,
                          double normalRadiusMm = 5.0);

}  // namespace likeness::forensic

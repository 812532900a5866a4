#pragma once
// Seed 000's Table I measures of a skull and its faces: facial length (its landmarks 1–10) and bizygomatic
// breadth (23–44), between named landmarks of our catalogues:
//
//   facial length         supraglabella – beneath-chin (Rhine); glabella – gnathion (Helmer);
//                         glabella – beneath-chin (Manhein); the first pair present is used
//   bizygomatic breadth   zygomatic-arch-l – -r (Rhine); lateral-zygomatic-l – -r (Helmer);
//                         root-of-zygoma-l – -r (Manhein)
//
// On the skull the landmarks are the dowel bases; on a face (a reconstruction, the true skin) each is the
// face's first point along the dowel from the base (behind the base when the face lies inside the bone) when
// the dowel's direction is known, else the face's point nearest the base.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/types.h"
#include "raycast/ray_scene.h"

namespace likeness::evaluation {

// A named landmark on the skull, with the dowel's direction when there is one.
struct MeasureLandmark {
    std::string name;
    Vec3 position = Vec3::Zero();
    std::optional<Vec3> direction;  // unit, outward
};

struct FaceMeasure {
    std::string name;      // "facial length", "bizygomatic breadth"
    std::string from, to;  // the landmark names used
    double skullMm = 0.0;
    std::vector<std::optional<double>> facesMm;  // one per face given; nullopt where a landmark found no point
};

// The measures whose landmarks are present (none when neither pair is complete), on the skull and on each
// of `faces` (mm).
std::vector<FaceMeasure> tableOneMeasures(std::span<const MeasureLandmark> landmarks,
                                          std::span<const raycast::RayScene* const> faces);

}  // namespace likeness::evaluation

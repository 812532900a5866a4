// Seed 000, section V, Table I: distances 1–10 and 23–44 on the skull and on each face; see face_measures.h.
#include "evaluation/face_measures.h"

#include <array>

namespace likeness::evaluation {
namespace {

struct MeasureRule {
    const char* name;
    std::vector<std::array<const char*, 2>> pairs;  // in order of preference
};

const std::vector<MeasureRule>& rules() {
    static const std::vector<MeasureRule> r{
        {"facial length", {{"supraglabella", "beneath-chin"}, {"glabella", "gnathion"}, {"glabella", "beneath-chin"}}},
        {"bizygomatic breadth",
         {{"zygomatic-arch-l", "zygomatic-arch-r"},
          {"lateral-zygomatic-l", "lateral-zygomatic-r"},
          {"root-of-zygoma-l", "root-of-zygoma-r"}}}};
    return r;
}

const MeasureLandmark* find(std::span<const MeasureLandmark> landmarks, const char* name) {
    for (const MeasureLandmark& l : landmarks)
        if (l.name == name) return &l;
    return nullptr;
}

// The face's point for a skull landmark: the first along the dowel (outward), else the first behind the base
// (a face inside the bone), else the nearest.
std::optional<Vec3> facePoint(const MeasureLandmark& l, const raycast::RayScene& face) {
    if (l.direction) {
        for (double side : {1.0, -1.0}) {
            raycast::Ray ray;
            ray.origin = l.position;
            ray.direction = side * *l.direction;
            if (const raycast::Hit h = face.intersect(ray); h.hit) return h.point;
        }
        return std::nullopt;
    }
    return face.closestPoint(l.position).point;
}

}  // namespace

std::vector<FaceMeasure> tableOneMeasures(std::span<const MeasureLandmark> landmarks,
                                          std::span<const raycast::RayScene* const> faces) {
    std::vector<FaceMeasure> out;
    for (const MeasureRule& rule : rules()) {
        for (const auto& [fromName, toName] : rule.pairs) {
            const MeasureLandmark* a = find(landmarks, fromName);
            const MeasureLandmark* b = find(landmarks, toName);
            if (!a || !b) continue;
            FaceMeasure m{rule.name, fromName, toName, (a->position - b->position).norm(), {}};
            for (const raycast::RayScene* face : faces) {
                const std::optional<Vec3> pa = facePoint(*a, *face), pb = facePoint(*b, *face);
                m.facesMm.push_back(pa && pb ? std::optional<double>((*pa - *pb).norm()) : std::nullopt);
            }
            out.push_back(std::move(m));
            break;
        }
    }
    return out;
}

}  // namespace likeness::evaluation

#pragma once
// Shared fixtures of the forensic tests: a synthetic, anatomically plausible landmark set in the frame
// +X subject's left, +Y up, +Z anterior (mm).

#include <vector>

#include "forensic/face_region.h"

namespace likeness::forensic::test {

inline std::vector<FaceLandmark> syntheticLandmarks() {
    std::vector<FaceLandmark> l = {
        {"supraglabella", {0, 60, 90}},     {"glabella", {0, 50, 95}},       {"nasion", {0, 40, 92}},
        {"end-of-nasals", {0, 20, 100}},    {"mid-philtrum", {0, -10, 95}},  {"upper-lip-margin", {0, -15, 96}},
        {"lower-lip-margin", {0, -25, 95}}, {"chin-lip-fold", {0, -35, 92}}, {"mental-eminence", {0, -45, 93}},
        {"beneath-chin", {0, -60, 80}},
    };
    const std::vector<FaceLandmark> left = {
        {"frontal-eminence", {25, 70, 80}}, {"supraorbital", {20, 45, 88}},   {"suborbital", {22, 25, 85}},
        {"lateral-orbit", {45, 35, 70}},    {"inferior-malar", {35, 10, 75}}, {"zygomatic-arch", {65, 15, 20}},
        {"supraglenoid", {65, 25, -10}},    {"gonion", {50, -40, 0}},         {"supra-m2", {30, -15, 70}},
        {"occlusal-line", {35, -20, 70}},   {"sub-m2", {30, -35, 65}},
    };
    for (const FaceLandmark& p : left) {
        l.push_back({p.name + "-l", p.position});
        l.push_back({p.name + "-r", Vec3(-p.position.x(), p.position.y(), p.position.z())});
    }
    return l;
}

}  // namespace likeness::forensic::test

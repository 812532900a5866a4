#pragma once
// Surfaces and files shared by the forensic tests.

#include <cmath>
#include <cstdlib>
#include <string>

#include "spline/generic_head.h"
#include "spline/hierarchical_surface.h"

namespace likeness::testing {

// A known head-like H-spline in the template frame: the generic head (level 0) with a nose, brow and
// chin added as smooth level-1 offsets along the normal.
inline spline::HierarchicalSurface analyticHead() {
    spline::HierarchicalSurface h = spline::makeGenericHead();
    h.refineAll(0);
    const auto points = h.activeControlPoints(1);
    std::vector<Vec3> offsets;
    const spline::SurfaceDomain& d = h.domain(1);
    for (const auto& [i, j] : points) {
        const double u = double(i) / d.cellsU, v = double(j) / d.cellsV;
        auto bump = [&](double cu, double cv, double su, double sv, double amp) {
            const double du = (u - cu) / su, dv = (v - cv) / sv;
            return amp * std::exp(-0.5 * (du * du + dv * dv));
        };
        const double n =
            bump(0.5, 0.6, 0.03, 0.06, 14.0) + bump(0.5, 0.72, 0.08, 0.03, 4.0) + bump(0.5, 0.42, 0.05, 0.04, 5.0);
        offsets.emplace_back(0.0, 0.0, n);
    }
    h.setOffsets(1, points, offsets);
    return h;
}

// The CGAL sample head (Debian libcgal-demo, data/meshes/head.off) when LIKENESS_CGAL_HEAD names it.
inline std::string cgalHead() {
    const char* p = std::getenv("LIKENESS_CGAL_HEAD");
    return p ? std::string(p) : std::string();
}

}  // namespace likeness::testing
// Shared fixtures of the forensic tests: synthetic, anatomically plausible landmark sets (Rhine, Helmer) in the frame
// +X subject's left, +Y up, +Z anterior (mm).

#include <vector>

#include "evaluation/face_region.h"

namespace likeness::forensic::test {

inline std::vector<evaluation::FaceLandmark> syntheticLandmarks() {
    std::vector<evaluation::FaceLandmark> l = {
        {"supraglabella", {0, 60, 90}},     {"glabella", {0, 50, 95}},       {"nasion", {0, 40, 92}},
        {"end-of-nasals", {0, 20, 100}},    {"mid-philtrum", {0, -10, 95}},  {"upper-lip-margin", {0, -15, 96}},
        {"lower-lip-margin", {0, -25, 95}}, {"chin-lip-fold", {0, -35, 92}}, {"mental-eminence", {0, -45, 93}},
        {"beneath-chin", {0, -60, 80}},
    };
    const std::vector<evaluation::FaceLandmark> left = {
        {"frontal-eminence", {25, 70, 80}}, {"supraorbital", {20, 45, 88}},   {"suborbital", {22, 25, 85}},
        {"lateral-orbit", {45, 35, 70}},    {"inferior-malar", {35, 10, 75}}, {"zygomatic-arch", {65, 15, 20}},
        {"supraglenoid", {65, 25, -10}},    {"gonion", {50, -40, 0}},         {"supra-m2", {30, -15, 70}},
        {"occlusal-line", {35, -20, 70}},   {"sub-m2", {30, -35, 65}},
    };
    for (const evaluation::FaceLandmark& p : left) {
        l.push_back({p.name + "-l", p.position});
        l.push_back({p.name + "-r", Vec3(-p.position.x(), p.position.y(), p.position.z())});
    }
    return l;
}

// Helmer's 53 landmarks (assets/landmarks/helmer.json) at plausible adult positions in the same frame.
inline std::vector<evaluation::FaceLandmark> syntheticHelmerLandmarks() {
    std::vector<evaluation::FaceLandmark> l = {
        {"vertex", {0, 120, -5}},
        {"trichion", {0, 95, 80}},
        {"metopion", {0, 78, 88}},
        {"ophryon", {0, 62, 92}},
        {"glabella", {0, 50, 95}},
        {"nasion", {0, 40, 92}},
        {"nasal-bone", {0, 30, 97}},
        {"end-of-nasal", {0, 20, 100}},
        {"subnasale", {0, -2, 92}},
        {"upper-lip", {0, -12, 95}},
        {"lower-lip", {0, -27, 94}},
        {"labiomental", {0, -35, 92}},
        {"pogonion", {0, -45, 93}},
        {"gnathion", {0, -55, 88}},
        {"opisthocranion", {0, 50, -95}},
    };
    const std::vector<evaluation::FaceLandmark> left = {
        {"lateral-nasal", {8, 25, 92}},
        {"alare", {12, 5, 88}},
        {"lateral-forehead", {30, 60, 80}},
        {"medial-supraorbital", {12, 46, 90}},
        {"orbitale", {22, 24, 85}},
        {"canine-fossa", {20, 3, 85}},
        {"upper-first-molar", {28, -15, 75}},
        {"lower-first-molar", {30, -33, 70}},
        {"mandibular", {20, -40, 82}},
        {"frontotemporale", {38, 65, 65}},
        {"lateral-orbit", {45, 38, 70}},
        {"lateral-zygomatic", {55, 20, 55}},
        {"zygomaxillare", {35, 5, 75}},
        {"midmandible", {40, -45, 45}},
        {"euryon", {72, 65, -20}},
        {"temporalis", {60, 45, 30}},
        {"zygomatic-arch", {65, 15, 20}},
        {"midmasseter", {55, -15, 15}},
        {"gonion", {50, -40, 0}},
    };
    for (const evaluation::FaceLandmark& p : left) {
        l.push_back({p.name + "-l", p.position});
        l.push_back({p.name + "-r", Vec3(-p.position.x(), p.position.y(), p.position.z())});
    }
    return l;
}

}  // namespace likeness::forensic::test

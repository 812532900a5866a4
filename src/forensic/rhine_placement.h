#pragma once
// Automatic placement of Rhine's 32 landmarks (seed 001, Appendix B; assets/landmarks/rhine.json) on a
// skull: the mid-sagittal plane fitted by reflective symmetry, then geometric rules on ray casts and
// profiles of the skull in that frame, one rule per landmark (documented in the .cpp).

#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "forensic/skull_model.h"

namespace likeness::forensic {

struct RhinePlacementOptions {
    // Rigid map from skull coordinates into the anatomical frame (+X subject's left, +Y up, +Z anterior):
    // anatomical = rotation × skull + translation. Identity: the skull is already (roughly) in that frame.
    Mat3 rotation = Mat3::Identity();
    Vec3 translation = Vec3::Zero();
    int symmetryIterations = 8;   // reflect-and-closest-point iterations of the mid-sagittal plane fit
    int symmetrySamples = 6000;   // skull vertices used by that fit
    double normalRadiusMm = 5.0;  // radius of the stable skull normal that becomes each dowel's direction
};

// How each landmark was found, and the fitted symmetry plane (skull coordinates).
struct RhinePlacementReport {
    Vec3 planeNormal = Vec3::UnitX();    // unit normal of the mid-sagittal plane, towards the subject's left
    double planeOffset = 0.0;            // plane: planeNormal · p = planeOffset, mm
    double symmetryRmsMm = 0.0;          // RMS distance of reflected vertices to the skull after the fit
    std::vector<std::string> methods;    // per dowel (same order as the DowelSet): the rule that placed it
    std::vector<double> snapDistanceMm;  // per dowel: how far the rule's point moved to reach the skull
};

// Places the 32 Rhine dowels (names as in rhine.json, landmarkSet "rhine") on the skull, bases on the
// surface and directions the stable skull normal; positions in skull coordinates. Throws Error naming the
// landmark when a rule finds no bone (e.g. a skull without mandible, or in a frame far from the options').
// Cost: a few hundred thousand ray casts, well under a second on a 100k-triangle skull.
DowelSet placeRhineDowels(const SkullModel& skull, const RhinePlacementOptions& options = {},
                          RhinePlacementReport* report = nullptr);

}  // namespace likeness::forensic

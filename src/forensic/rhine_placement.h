#pragma once
// Automatic placement of Rhine's 32 landmarks (seed 001, Appendix B; assets/landmarks/rhine.json) on a
// skull by seed 000's scheme (section III.A): the skull oriented (the mid-sagittal plane fitted by
// reflective symmetry, skull_symmetry.h; the Frankfurt horizontal estimated from the orbits and the ear
// openings, frankfurt_horizontal.h, which the user can tilt), landmarks located in its front, left, right (and
// inferior) projections by geometric rules, one per landmark (documented in the .cpp), and back-projected onto
// the bone.

#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "forensic/frankfurt_horizontal.h"
#include "forensic/skull_model.h"
#include "forensic/skull_projection.h"

namespace likeness::forensic {

struct RhinePlacementOptions {
    // Rigid map from skull coordinates into the anatomical frame (+X subject's left, +Y up, +Z anterior):
    // anatomical = rotation × skull + translation. Identity: the skull is already (roughly) in that frame.
    Mat3 rotation = Mat3::Identity();
    Vec3 translation = Vec3::Zero();
    int symmetryIterations = 8;   // reflect-and-closest-point iterations of the mid-sagittal plane fit
    int symmetrySamples = 6000;   // skull vertices used by that fit
    double normalRadiusMm = 5.0;  // radius of the stable skull normal that becomes each dowel's direction
    // Orient the skull to the Frankfurt horizontal found on it before the landmarks are located (off: keep
    // the pitch of `rotation`).
    bool frankfurt = true;
    // The user's correction of the orientation, degrees about the left-right axis, applied after the
    // estimate; positive turns the face up (orbitale above porion).
    double frankfurtTiltDeg = 0.0;
};

// A landmark the placement left out: its rule found no bone (a skull without mandible, nasal bones, an arch),
// or it needs a landmark that was left out, which the reason names ("depends on beneath-chin").
struct SkippedLandmark {
    std::string name;    // as in rhine.json, with its -l/-r suffix
    std::string reason;  // what the rule did not find
};

// "beneath-chin (no mandible under the front of the skull), gonion-l (depends on beneath-chin)": the list as
// one line of text, empty when nothing was left out.
std::string describeSkipped(const std::vector<SkippedLandmark>& skipped);

// How each landmark was found, what was left out, and the fitted symmetry plane (skull coordinates).
struct RhinePlacementReport {
    Vec3 planeNormal = Vec3::UnitX();    // unit normal of the mid-sagittal plane, towards the subject's left
    double planeOffset = 0.0;            // plane: planeNormal · p = planeOffset, mm
    double symmetryRmsMm = 0.0;          // RMS distance of reflected vertices to the skull after the fit
    std::vector<std::string> methods;    // per dowel (same order as the DowelSet): the rule that placed it
    std::vector<double> snapDistanceMm;  // per dowel: how far the rule's point moved to reach the skull
    std::vector<SkippedLandmark> skipped;  // the landmarks not placed, in the catalogue's order
    FrankfurtEstimate frankfurt;
    AnatomicalFrame frame;  // the frame the landmarks were located in (symmetry plane x = 0, Frankfurt-level)
};

// Places the 32 Rhine dowels (names as in rhine.json, landmarkSet "rhine") on the skull, bases on the
// surface and directions the stable skull normal; positions in skull coordinates. A landmark whose rule finds
// no bone is left out, with those that need it, and listed in the report's `skipped`. Throws Error when too
// little is left to orient the skull: no nasion on the midline profile, no orbit, or no dowels that
// anatomicalFrameFromDowels can orient (e.g. a skull in a frame far from the options').
// Cost: a few hundred thousand ray casts, well under a second on a 100k-triangle skull.
DowelSet placeRhineDowels(const SkullModel& skull, const RhinePlacementOptions& options = {},
                          RhinePlacementReport* report = nullptr);

}  // namespace likeness::forensic

#pragma once
// The mid-sagittal plane of a skull by reflective symmetry: the plane through which the skull best matches
// its own mirror image, fitted by a reflection ICP. It is the x = 0 plane of the frame the automatic landmarks
// are located in (seed 000, section III.A: "the skull needs to be oriented previously").

#include "core/types.h"
#include "forensic/skull_model.h"
#include "forensic/skull_projection.h"

namespace likeness::forensic {

struct SymmetryPlaneOptions {
    int iterations = 8;  // reflect-and-closest-point iterations
    int samples = 6000;  // skull vertices used by the fit (every n-th vertex)
};

struct SymmetryPlane {
    // `initial` re-based on the plane: local x = 0 is the plane, +x towards the subject's left (the side of
    // `initial`'s +X), local y the projection of `initial`'s up axis onto the plane.
    AnatomicalFrame frame;
    Vec3 normal = Vec3::UnitX();  // unit normal, skull coordinates, towards the subject's left
    double offsetMm = 0.0;        // the plane: normal · p = offsetMm (skull coordinates)
    double rmsMm = 0.0;           // RMS distance of the kept reflected vertices to the skull in the last iteration
};

// Fits the mid-sagittal plane of `skull`, starting from the plane x = 0 of `initial` (a rough anatomical
// frame: +X the subject's left) moved to the bounding-box centre. Throws Error ("mid-sagittal plane: ...") when
// fewer than 10 vertex pairs are symmetric. Cost: options.iterations × options.samples closest-point queries.
SymmetryPlane fitSymmetryPlane(const SkullModel& skull, const AnatomicalFrame& initial,
                               const SymmetryPlaneOptions& options = {});

}  // namespace likeness::forensic

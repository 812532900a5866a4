#pragma once
// The naive baseline reconstruction: the skull offset outward along its normals by the tissue depths,
// interpolated between the dowels by inverse distance. Its faults (inner skull surfaces, teeth and nasal
// aperture carried into the "face", no nose) are what the evaluation should expose.

#include <cstddef>
#include <span>

#include "mesh/triangle_mesh.h"

namespace likeness::evaluation {

// A tissue depth at a point of the skull.
struct OffsetDowel {
    Vec3 position = Vec3::Zero();  // on the skull, mm
    double depth = 0.0;            // tissue depth, mm, >= 0
};

struct NaiveOffsetOptions {
    // Inverse-distance weights w_i = 1 / |x - p_i|^power, Euclidean (straight-line, not geodesic) distance in
    // mm from the skull vertex x to dowel p_i; a vertex on a dowel takes its depth exactly. > 0.
    double power = 2.0;
    // Passes of 1-ring averaging of the angle-weighted vertex normals before offsetting (smooths the noise of
    // a CT-derived skull); 0 keeps the plain normals.
    int normalSmoothingPasses = 3;
    // Keep only the outer surface: a vertex whose outward ray meets the skull again (inner cranial wall,
    // sinuses, the far side of thin bone) is dropped with the triangles that use it.
    bool outerSurfaceOnly = true;
};

struct NaiveOffsetResult {
    mesh::TriangleMesh mesh;          // the offset surface, mm, with the smoothed normals
    std::size_t droppedVertices = 0;  // by outerSurfaceOnly
};

// Offsets every skull vertex along its smoothed outward normal (outward: by the sign of the signed volume)
// by the inverse-distance-weighted depth. Throws Error for no dowels, a negative or non-finite depth, a
// skull without triangles, or when nothing of the outer surface remains. O(V * dowels + V log F).
NaiveOffsetResult naiveOffsetReconstruction(const mesh::TriangleMesh& skull, std::span<const OffsetDowel> dowels,
                                            const NaiveOffsetOptions& options = {});

}  // namespace likeness::evaluation

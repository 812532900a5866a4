#pragma once
// The growth landmark file: JSON, "format": "likeness-growth-landmarks/1", positions in mm (mesh
// coordinates), ages in years:
//   {"format", "units": "mm", "age_units": "years", "mesh"?, "interpolation"?: "linear"|"smooth",
//    "landmarks": [{"name", "vertex", "radius_mm"?, "keyframes": [{"age", "position": [x, y, z]}, ...]}]}

#include <string>
#include <vector>

#include "growth/growth_landmark.h"
#include "mesh/triangle_mesh.h"

namespace likeness::growth {

struct GrowthLandmarkSet {
    std::string mesh;  // the mesh the vertex indices refer to (informative; may be empty)
    Interpolation interpolation = Interpolation::Linear;
    std::vector<GrowthLandmark> landmarks;

    // The landmark named `name`, or null.
    const GrowthLandmark* find(const std::string& name) const;
};

// Whether a landmark file may list no landmarks: the files `likeness grow` and the weights take need one at
// least; a project's own file holds none while its Growth workspace has none yet.
enum class EmptyLandmarks { Refused, Allowed };

// Reads and checks a landmark file: unique non-empty names, vertex indices >= 0, at least one keyframe
// with finite positions and strictly ascending ages, positive radii. Throws Error naming the file,
// the landmark and the field.
GrowthLandmarkSet readGrowthLandmarks(const std::string& path, EmptyLandmarks empty = EmptyLandmarks::Refused);

// Saves atomically (the previous file survives a failed write).
void writeGrowthLandmarks(const std::string& path, const GrowthLandmarkSet& set);

// Throws Error naming `context` when a landmark's vertex is outside `mesh`.
void checkLandmarksOnMesh(const GrowthLandmarkSet& set, const mesh::TriangleMesh& mesh, const std::string& context);

}  // namespace likeness::growth

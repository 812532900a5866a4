#pragma once
// The reference triangle network over a skull's dowels (seed 000, Fig. 4), built automatically so it
// fits any subset of a catalogue: the dowel bases are unrolled onto a cylinder around the head's
// vertical axis (angle × mean radius, height) and triangulated by Delaunay; triangles with an edge
// longer than a limit (spanning missing bone or the open back of the network) are dropped.

#include <array>
#include <span>
#include <vector>

#include "core/types.h"

namespace likeness::forensic {

struct LandmarkNetworkOptions {
    double maxEdgeMm = 60.0;  // drop triangles with a longer edge (3D distance between bases)
};

// `points` in the head frame (+Y up, +Z anterior, the vertical axis through the origin), mm. Returns
// triangles as indices into `points`, counter-clockwise seen from outside the head.
std::vector<std::array<int, 3>> landmarkNetwork(std::span<const Vec3> points,
                                                const LandmarkNetworkOptions& options = {});

// Delaunay triangulation of 2D points (Bowyer–Watson, O(n²) for the few dozen landmarks here);
// counter-clockwise triangles. Duplicate points are skipped.
std::vector<std::array<int, 3>> delaunay2d(std::span<const Vec2> points);

}  // namespace likeness::forensic

#pragma once
// The control net of one level of a hierarchical surface as plain data, for drawing it (render::SceneNet)
// and picking its points.

#include <array>
#include <vector>

#include "core/types.h"
#include "spline/hierarchical_surface.h"

namespace likeness::spline {

struct ControlNet {
    std::vector<Vec3> points;                 // world positions in the level's cumulative net, mm
    std::vector<std::array<int, 2>> logical;  // per point: its logical (i, j) on the level
    std::vector<std::array<int, 2>> edges;    // index pairs into points: neighbours along u and along v
};

// Level 0: every stored control point; finer levels: the active (editable) points, with edges only between
// active neighbours. A closed crown's pole row is one point (logical (0, cellsV)) joined to the ring below.
// Cost: O(points of the level).
ControlNet controlNet(const HierarchicalSurface& surface, int level);

}  // namespace likeness::spline

#pragma once
// Triangulation of one planar or nearly planar polygon given as vertex indices: small convex polygons
// (up to 16 corners) are fanned, others ear-clipped in the plane of their Newell normal; repeated corners
// and triangles without area are dropped and counted.

#include <cstddef>
#include <span>
#include <vector>

#include "core/types.h"

namespace likeness::mesh {

// What triangulatePolygon left out of a polygon.
struct PolygonDrops {
    std::size_t corners = 0;    // consecutive repeats of a corner (cyclically), dropped before triangulating
    std::size_t triangles = 0;  // triangles of (near) zero area, or the whole polygon when < 3 corners remain
};

// Appends triangles covering the polygon `corners` (indices into `positions`, in the polygon's order,
// each < positions.size()) to `faces`, wound as the polygon is. A concave polygon keeps its area exactly;
// a self-intersecting or non-planar one is covered as well as ear clipping can. About 3n ear tests, each
// against the reflex corners near the candidate (a grid): 0.1 s for a 65 536-corner comb, star or spiral.
PolygonDrops triangulatePolygon(const std::vector<Vec3>& positions, std::span<const int> corners,
                                std::vector<Eigen::Vector3i>& faces);

}  // namespace likeness::mesh

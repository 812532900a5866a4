#pragma once
// Sculpting the face (seed 002, Fig. 8): hand edits recorded as SculptEdits (project.h) and applied on
// top of every fit, and the soft selection that spreads one drag over the control points around it.

#include <vector>

#include "project/project.h"
#include "spline/hierarchical_surface.h"

namespace likeness::document {

// Applies `edits` to a fitted surface: the refinements (coarsest parent level first), then level 0's
// world displacements, then each finer level's local offsets added to the fitted ones. Throws Error naming
// the level and point when an edit does not fit the surface (a missing level, a cell outside the level, a
// point outside the refined region).
void applySculpt(spline::HierarchicalSurface& surface, const project::SculptEdits& edits);

// The logical index a control point is stored under (u wrapped into [0, cellsU) on a periodic level, the
// level-0 pole as column 0), so one point has one key in SculptEdits.
project::ControlIndex canonicalControlIndex(const spline::HierarchicalSurface& surface, int level,
                                            project::ControlIndex point);

struct SoftSelection {
    std::vector<project::ControlIndex> points;  // editable points of the level, the centre first
    std::vector<double> weights;  // (1 - (d/r)^2)^2 of each point's distance d to the centre; 1 at the centre
};

// The editable control points of `level` whose positions in the level's cumulative net lie within
// `radiusMm` of the centre's, weighted by a smooth fall-off; radius 0 selects the centre alone. Throws
// Error when the level is missing or the centre is not editable.
SoftSelection softSelection(const spline::HierarchicalSurface& surface, int level, project::ControlIndex centre,
                            double radiusMm);

}  // namespace likeness::document

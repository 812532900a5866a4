#pragma once
// Commands of step 4, Sculpt (seed 002, Fig. 8): moving control points of a level of the active face, and
// refining a region to create finer control points there. The edits are recorded in Project::sculpt and
// applied after every fit, so they survive refits and variant switches.

#include <cstdint>
#include <memory>
#include <vector>

#include "document/command.h"

namespace likeness::document {

// Moves control point `centre` of `level` of the active face by the world-space `delta` (mm), with its
// neighbours within `radiusMm` following by the soft-selection weights (radius 0: the point alone). On a
// level >= 1 the move is stored as local-frame offsets, so it rides along when coarser levels change.
// Successive moves of the same point, level and radius with the same non-zero `drag` id merge into one
// undo step. Error when there is no face yet, the level is missing or the point is not editable.
std::unique_ptr<Command> moveControlPoints(int level, project::ControlIndex centre, const Vec3& delta,
                                           double radiusMm = 0, std::uint64_t drag = 0);

// Refines `cells` of level `parentLevel` into level parentLevel + 1 (a new finest level when parentLevel is
// the finest); the face does not change until its new control points move. Error for a level beyond the
// finest or a cell outside the level.
std::unique_ptr<Command> refineRegion(int parentLevel, const std::vector<project::CellIndex>& cells);

}  // namespace likeness::document

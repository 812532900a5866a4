#include "document/sculpt.h"

#include "core/error.h"

namespace likeness::document {
namespace {

void requireLevel(const spline::HierarchicalSurface& surface, int level, const char* what) {
    if (level < 0 || level >= surface.levelCount())
        throw Error(std::string(what) + ": level " + std::to_string(level) + " does not exist (the face has " +
                    std::to_string(surface.levelCount()) + " levels)");
}

}  // namespace

void applySculpt(spline::HierarchicalSurface& surface, const project::SculptEdits& edits) {
    for (const auto& [parent, cells] : edits.refined) {
        requireLevel(surface, parent, "sculpt refinement");
        surface.refine(parent, std::vector<project::CellIndex>(cells.begin(), cells.end()));
    }
    for (const auto& [level, points] : edits.offsets) {
        requireLevel(surface, level, "sculpt offsets");
        std::vector<project::ControlIndex> where;
        std::vector<Vec3> values;
        for (const auto& [ij, offset] : points) {
            where.push_back(ij);
            values.push_back(level == 0 ? offset : surface.offset(level, ij[0], ij[1]) + offset);
        }
        if (level == 0)
            surface.moveControlPoints(0, where, values);
        else
            surface.setOffsets(level, where, values);
    }
}

project::ControlIndex canonicalControlIndex(const spline::HierarchicalSurface& surface, int level,
                                            project::ControlIndex point) {
    const spline::SurfaceDomain& d = surface.domain(level);
    if (d.periodicU) point[0] = ((point[0] % d.cellsU) + d.cellsU) % d.cellsU;
    if (level == 0 && d.closedCrown && point[1] == d.cellsV) point[0] = 0;  // the pole is one point
    return point;
}

SoftSelection softSelection(const spline::HierarchicalSurface& surface, int level, project::ControlIndex centre,
                            double radiusMm) {
    requireLevel(surface, level, "sculpt");
    centre = canonicalControlIndex(surface, level, centre);
    if (!surface.isActive(level, centre[0], centre[1]))
        throw Error("control point (" + std::to_string(centre[0]) + ", " + std::to_string(centre[1]) + ") of level " +
                    std::to_string(level) + " is not editable (outside the refined region or locked at the crown)");
    SoftSelection s;
    s.points.push_back(centre);
    s.weights.push_back(1.0);
    if (!(radiusMm > 0)) return s;

    const spline::SurfaceDomain& d = surface.domain(level);
    std::vector<project::ControlIndex> candidates;
    if (level == 0) {
        for (std::size_t st = 0; st < d.size(); ++st) {
            const auto ij = d.logicalIndex(static_cast<int>(st));
            // The pole is stored once per column; it is one point.
            if (d.closedCrown && ij[1] == d.cellsV && ij[0] != 0) continue;
            candidates.push_back(ij);
        }
    } else {
        candidates = surface.activeControlPoints(level);
    }
    const Vec3 c = surface.controlPoint(level, centre[0], centre[1]);
    for (const project::ControlIndex& ij : candidates) {
        if (ij == centre) continue;
        const double dist = (surface.controlPoint(level, ij[0], ij[1]) - c).norm();
        if (dist >= radiusMm) continue;
        const double t = 1.0 - (dist / radiusMm) * (dist / radiusMm);
        s.points.push_back(ij);
        s.weights.push_back(t * t);
    }
    return s;
}

}  // namespace likeness::document

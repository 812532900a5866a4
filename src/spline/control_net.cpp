#include "spline/control_net.h"

#include <cassert>

namespace likeness::spline {

ControlNet controlNet(const HierarchicalSurface& surface, int level) {
    assert(level >= 0 && level < surface.levelCount());
    const SurfaceDomain& d = surface.domain(level);
    ControlNet net;
    std::vector<int> pointOf(d.size(), -1);
    int pole = -1;
    for (int s = 0; s < static_cast<int>(d.size()); ++s) {
        const auto [i, j] = d.logicalIndex(s);
        if (level > 0 && !surface.isActive(level, i, j)) continue;
        if (d.closedCrown && j == d.cellsV) {
            if (pole < 0) {
                pole = static_cast<int>(net.points.size());
                net.points.push_back(surface.controlPoint(level, 0, j));
                net.logical.push_back({0, j});
            }
            pointOf[s] = pole;
            continue;
        }
        pointOf[s] = static_cast<int>(net.points.size());
        net.points.push_back(surface.controlPoint(level, i, j));
        net.logical.push_back({i, j});
    }
    const int lastColumn = d.cellsU + 1;  // open u: logical columns -1 .. cellsU + 1
    const int lastRow = d.closedCrown ? d.cellsV : d.cellsV + 1;
    const auto join = [&](int a, int b) {
        if (a >= 0 && b >= 0 && a != b) net.edges.push_back({a, b});
    };
    for (int s = 0; s < static_cast<int>(d.size()); ++s) {
        if (pointOf[s] < 0) continue;
        const auto [i, j] = d.logicalIndex(s);
        if (j == d.cellsV && d.closedCrown) continue;  // the pole has no neighbours along u or above
        if (d.periodicU || i + 1 <= lastColumn) join(pointOf[s], pointOf[d.storageIndex(i + 1, j)]);
        if (j + 1 <= lastRow) join(pointOf[s], pointOf[d.storageIndex(i, j + 1)]);
    }
    return net;
}

}  // namespace likeness::spline

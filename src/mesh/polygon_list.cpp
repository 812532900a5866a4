#include "mesh/polygon_list.h"

#include <algorithm>

#include "core/error.h"
#include "core/log.h"

namespace likeness::mesh::detail {

void requirePolygonCorners(std::size_t n, const std::string& name, const std::string& where) {
    if (n > kMaxPolygonCorners)
        throwFileError(name, "polygon with " + std::to_string(n) + " corners, more than the " +
                                 std::to_string(kMaxPolygonCorners) + " allowed" + where);
}

void PolygonList::add(std::span<const int> corners, std::size_t place) {
    corners_.insert(corners_.end(), corners.begin(), corners.end());
    starts_.push_back(corners_.size());
    places_.push_back(place);
}

void PolygonList::requireIndicesBelow(std::size_t count, const std::string& name) const {
    for (std::size_t k = 0; k < places_.size(); ++k)
        for (std::size_t i = starts_[k]; i < starts_[k + 1]; ++i)
            if (corners_[i] < 0 || static_cast<std::size_t>(corners_[i]) >= count)
                throwFileError(name, unit_ + " " + std::to_string(places_[k]) + " refers to vertex " +
                                         std::to_string(corners_[i]) + " but there are " + std::to_string(count) +
                                         " vertices");
}

PolygonDrops PolygonList::triangulate(TriangleMesh& mesh, const std::string& name) const {
    mesh.faces.reserve(mesh.faces.size() + corners_.size() - 2 * places_.size());
    PolygonDrops total;
    std::size_t polygons = 0, first = 0;
    for (std::size_t k = 0; k < places_.size(); ++k) {
        const std::span<const int> corners(corners_.data() + starts_[k], starts_[k + 1] - starts_[k]);
        const PolygonDrops drops = triangulatePolygon(mesh.positions, corners, mesh.faces);
        if (drops.corners == 0 && drops.triangles == 0) continue;
        if (polygons++ == 0) first = places_[k];
        total.corners += drops.corners;
        total.triangles += drops.triangles;
    }
    const auto count = [](std::size_t n, const char* what) {
        return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
    };
    if (polygons > 0)
        logWarning(name + ": dropped " + count(total.corners, "repeated corner") + " and " +
                   count(total.triangles, "triangle") + " without area (" + count(polygons, "face") +
                   ", the first at " + unit_ + " " + std::to_string(first) + ")");
    return total;
}

}  // namespace likeness::mesh::detail

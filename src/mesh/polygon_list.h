#pragma once
// The polygons a reader meets, kept in file order and triangulated once every vertex position is known
// (a PLY file may list its faces before its vertices). Not part of the public API.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "mesh/triangulate_polygon.h"

namespace likeness::mesh::detail {

// The most corners one polygon may have. Ear clipping a concave polygon of this size takes about
// 0.1 s (docs/formats.md); larger polygons are refused rather than risk minutes and gigabytes.
inline constexpr std::size_t kMaxPolygonCorners = 65536;

// Throws Error "<name>: polygon with N corners, more than the 65536 allowed<where>" when n exceeds the limit.
void requirePolygonCorners(std::size_t n, const std::string& name, const std::string& where);

class PolygonList {
  public:
    // `unit` says what a polygon's place counts in messages: "line" (text readers) or "face".
    explicit PolygonList(std::string unit) : unit_(std::move(unit)) {}

    // Adds a polygon of at least three vertex indices found at `place` (a line or face number).
    void add(std::span<const int> corners, std::size_t place);
    std::size_t size() const { return places_.size(); }

    // Throws Error "<name>: <unit> N refers to vertex V but there are <count> vertices" for an index >= count.
    void requireIndicesBelow(std::size_t count, const std::string& name) const;

    // Appends every polygon's triangles to mesh.faces (triangulatePolygon) and logs one warning naming
    // `name` when repeated corners or triangles without area were dropped; returns what was dropped.
    // Indices must be in range.
    PolygonDrops triangulate(TriangleMesh& mesh, const std::string& name) const;

  private:
    std::string unit_;
    std::vector<int> corners_;            // every polygon's corners, one after another
    std::vector<std::size_t> starts_{0};  // polygon k is corners_[starts_[k], starts_[k + 1])
    std::vector<std::size_t> places_;     // polygon k was found at places_[k]
};

}  // namespace likeness::mesh::detail

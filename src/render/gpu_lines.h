#pragma once
// Coloured points and line segments in GPU buffers: control nets, dowel-to-face lines. Needs a current GL
// 3.3 core context for its whole life.

#include <array>
#include <cstddef>
#include <vector>

#include "core/types.h"

namespace likeness::render {

class GpuLines {
  public:
    GpuLines() = default;
    ~GpuLines();
    GpuLines(GpuLines&& other) noexcept;
    GpuLines& operator=(GpuLines&& other) noexcept;
    GpuLines(const GpuLines&) = delete;
    GpuLines& operator=(const GpuLines&) = delete;

    // Replaces the contents: `points` (mm) with one sRGB colour each (same size), and `segments` as index
    // pairs into `points`. Throws Error on a GL error.
    void upload(const std::vector<Vec3>& points, const std::vector<Eigen::Vector3f>& colours,
                const std::vector<std::array<int, 2>>& segments);
    // Draws the segments (GL_LINES), or the points (GL_POINTS), with the bound program.
    void drawSegments() const;
    void drawPoints() const;

    std::size_t pointCount() const { return points_; }
    std::size_t segmentCount() const { return segments_; }

  private:
    void release();

    unsigned vao_ = 0, vertices_ = 0, indices_ = 0;
    std::size_t points_ = 0, segments_ = 0;
};

}  // namespace likeness::render

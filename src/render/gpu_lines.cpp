#include "render/gpu_lines.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include <epoxy/gl.h>

#include "render/gl_error.h"
#include "render/gpu_mesh.h"

namespace likeness::render {

GpuLines::~GpuLines() {
    release();
}

GpuLines::GpuLines(GpuLines&& other) noexcept
    : vao_(std::exchange(other.vao_, 0)),
      vertices_(std::exchange(other.vertices_, 0)),
      indices_(std::exchange(other.indices_, 0)),
      points_(std::exchange(other.points_, 0)),
      segments_(std::exchange(other.segments_, 0)) {}

GpuLines& GpuLines::operator=(GpuLines&& other) noexcept {
    if (this != &other) {
        release();
        vao_ = std::exchange(other.vao_, 0);
        vertices_ = std::exchange(other.vertices_, 0);
        indices_ = std::exchange(other.indices_, 0);
        points_ = std::exchange(other.points_, 0);
        segments_ = std::exchange(other.segments_, 0);
    }
    return *this;
}

void GpuLines::release() {
    if (vao_ == 0) return;
    const GLuint buffers[] = {vertices_, indices_};
    glDeleteBuffers(2, buffers);
    glDeleteVertexArrays(1, &vao_);
    vao_ = vertices_ = indices_ = 0;
}

void GpuLines::upload(const std::vector<Vec3>& points, const std::vector<Eigen::Vector3f>& colours,
                      const std::vector<std::array<int, 2>>& segments) {
    assert(points.size() == colours.size());
    if (vao_ == 0) {
        glGenVertexArrays(1, &vao_);
        GLuint buffers[2];
        glGenBuffers(2, buffers);
        vertices_ = buffers[0];
        indices_ = buffers[1];
    }
    // Interleaved position (3 floats) and colour (3 floats).
    std::vector<float> data;
    data.reserve(6 * points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (int k = 0; k < 3; ++k) data.push_back(static_cast<float>(points[i][k]));
        for (int k = 0; k < 3; ++k) data.push_back(colours[i][k]);
    }
    std::vector<GLuint> idx;
    idx.reserve(2 * segments.size());
    for (const auto& s : segments) {
        assert(s[0] >= 0 && s[1] >= 0 && static_cast<std::size_t>(std::max(s[0], s[1])) < points.size());
        idx.push_back(static_cast<GLuint>(s[0]));
        idx.push_back(static_cast<GLuint>(s[1]));
    }
    points_ = points.size();
    segments_ = segments.size();
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vertices_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
    const GLsizei stride = 6 * sizeof(float);
    glEnableVertexAttribArray(kPositionAttribute);
    glVertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(kColourAttribute);
    glVertexAttribPointer(kColourAttribute, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(GLuint)), idx.data(),
                 GL_DYNAMIC_DRAW);
    glBindVertexArray(0);
    checkGlError("uploading " + std::to_string(points_) + " line points");
}

void GpuLines::drawSegments() const {
    if (segments_ == 0) return;
    glBindVertexArray(vao_);
    glDrawElements(GL_LINES, static_cast<GLsizei>(2 * segments_), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

void GpuLines::drawPoints() const {
    if (points_ == 0) return;
    glBindVertexArray(vao_);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points_));
    glBindVertexArray(0);
}

}  // namespace likeness::render

#include "render/gpu_mesh.h"

#include <utility>
#include <vector>

#include <epoxy/gl.h>

#include "render/gl_error.h"

namespace likeness::render {
namespace {

std::vector<float> floats(const std::vector<Vec3>& values) {
    std::vector<float> out;
    out.reserve(3 * values.size());
    for (const Vec3& v : values)
        for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(v[k]));
    return out;
}

// Uploads `bytes` into `buffer`, in place when the size is unchanged.
void fill(GLenum target, GLuint buffer, const void* bytes, std::size_t size, std::size_t previousSize) {
    glBindBuffer(target, buffer);
    if (size == previousSize)
        glBufferSubData(target, 0, static_cast<GLsizeiptr>(size), bytes);
    else
        glBufferData(target, static_cast<GLsizeiptr>(size), bytes, GL_STATIC_DRAW);
}

}  // namespace

GpuMesh::~GpuMesh() {
    release();
}

GpuMesh::GpuMesh(GpuMesh&& other) noexcept
    : vao_(std::exchange(other.vao_, 0)),
      positions_(std::exchange(other.positions_, 0)),
      normals_(std::exchange(other.normals_, 0)),
      colours_(std::exchange(other.colours_, 0)),
      indices_(std::exchange(other.indices_, 0)),
      vertices_(std::exchange(other.vertices_, 0)),
      triangles_(std::exchange(other.triangles_, 0)),
      hasColours_(std::exchange(other.hasColours_, false)) {}

GpuMesh& GpuMesh::operator=(GpuMesh&& other) noexcept {
    if (this != &other) {
        release();
        vao_ = std::exchange(other.vao_, 0);
        positions_ = std::exchange(other.positions_, 0);
        normals_ = std::exchange(other.normals_, 0);
        colours_ = std::exchange(other.colours_, 0);
        indices_ = std::exchange(other.indices_, 0);
        vertices_ = std::exchange(other.vertices_, 0);
        triangles_ = std::exchange(other.triangles_, 0);
        hasColours_ = std::exchange(other.hasColours_, false);
    }
    return *this;
}

void GpuMesh::release() {
    if (vao_ == 0) return;
    const GLuint buffers[] = {positions_, normals_, colours_, indices_};
    glDeleteBuffers(4, buffers);
    glDeleteVertexArrays(1, &vao_);
    vao_ = positions_ = normals_ = colours_ = indices_ = 0;
}

void GpuMesh::upload(const mesh::TriangleMesh& mesh) {
    if (vao_ == 0) {
        glGenVertexArrays(1, &vao_);
        GLuint buffers[4];
        glGenBuffers(4, buffers);
        positions_ = buffers[0];
        normals_ = buffers[1];
        colours_ = buffers[2];
        indices_ = buffers[3];
    }
    const std::size_t oldVertices = vertices_, oldTriangles = triangles_;
    const bool hadColours = hasColours_;
    vertices_ = mesh.positions.size();
    triangles_ = mesh.faces.size();
    hasColours_ = mesh.colors.size() == vertices_ && vertices_ > 0;

    glBindVertexArray(vao_);
    const std::vector<float> p = floats(mesh.positions);
    fill(GL_ARRAY_BUFFER, positions_, p.data(), p.size() * sizeof(float), 3 * oldVertices * sizeof(float));
    glEnableVertexAttribArray(kPositionAttribute);
    glVertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);

    std::vector<float> n;
    if (mesh.normals.size() == vertices_) {
        n = floats(mesh.normals);
    } else {
        mesh::TriangleMesh copy;
        copy.positions = mesh.positions;
        copy.faces = mesh.faces;
        copy.computeVertexNormals();
        n = floats(copy.normals);
    }
    fill(GL_ARRAY_BUFFER, normals_, n.data(), n.size() * sizeof(float), 3 * oldVertices * sizeof(float));
    glEnableVertexAttribArray(kNormalAttribute);
    glVertexAttribPointer(kNormalAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);

    if (hasColours_) {
        fill(GL_ARRAY_BUFFER, colours_, mesh.colors.data(), 3 * vertices_, hadColours ? 3 * oldVertices : 0);
        glEnableVertexAttribArray(kColourAttribute);
        glVertexAttribPointer(kColourAttribute, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
    } else {
        glDisableVertexAttribArray(kColourAttribute);
    }

    std::vector<GLuint> idx;
    idx.reserve(3 * triangles_);
    for (const Vec3i& f : mesh.faces)
        for (int k = 0; k < 3; ++k) idx.push_back(static_cast<GLuint>(f[k]));
    fill(GL_ELEMENT_ARRAY_BUFFER, indices_, idx.data(), idx.size() * sizeof(GLuint), 3 * oldTriangles * sizeof(GLuint));
    glBindVertexArray(0);
    checkGlError("uploading a mesh of " + std::to_string(vertices_) + " vertices");
}

void GpuMesh::draw() const {
    if (triangles_ == 0) return;
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * triangles_), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

}  // namespace likeness::render

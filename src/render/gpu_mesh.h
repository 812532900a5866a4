#pragma once
// A TriangleMesh in GPU buffers (habit 4: the maths emits the mesh, this uploads it): float positions,
// unit normals (computed when the mesh has none) and, when present, per-vertex colours, drawn as indexed
// triangles. Needs a current GL 3.3 core context for its whole life.

#include <cstddef>

#include "mesh/triangle_mesh.h"

namespace likeness::render {

// Vertex attribute locations shared with shaders/surface.vert and shaders/wire.vert.
constexpr unsigned kPositionAttribute = 0;
constexpr unsigned kNormalAttribute = 1;
constexpr unsigned kColourAttribute = 2;

class GpuMesh {
  public:
    GpuMesh() = default;
    explicit GpuMesh(const mesh::TriangleMesh& mesh) { upload(mesh); }
    ~GpuMesh();
    GpuMesh(GpuMesh&& other) noexcept;
    GpuMesh& operator=(GpuMesh&& other) noexcept;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // Replaces the contents, reusing the buffers' storage when the sizes are unchanged (interactive refits
    // re-upload the face). Throws Error on a GL error. Cost: O(V + F), plus normals when the mesh has none.
    void upload(const mesh::TriangleMesh& mesh);
    // Draws the triangles with the bound program (attributes at the locations above).
    void draw() const;

    bool hasColours() const { return hasColours_; }
    std::size_t vertexCount() const { return vertices_; }
    std::size_t triangleCount() const { return triangles_; }

  private:
    void release();

    unsigned vao_ = 0, positions_ = 0, normals_ = 0, colours_ = 0, indices_ = 0;
    std::size_t vertices_ = 0, triangles_ = 0;
    bool hasColours_ = false;
};

}  // namespace likeness::render

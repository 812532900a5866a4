#pragma once
// A skull ready for dowel work: the mesh, its ray scene, face normals and areas, face adjacency and
// whether it is closed, built once and shared by placement, projection and validation.

#include <array>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "raycast/ray_scene.h"

namespace likeness::forensic {

class SkullModel {
  public:
    // Builds the BVH and adjacency: O(F log F). Throws Error for a mesh without faces.
    explicit SkullModel(mesh::TriangleMesh mesh);

    const mesh::TriangleMesh& mesh() const { return mesh_; }
    const raycast::RayScene& scene() const { return scene_; }
    // Whether every edge has two faces (then inside/outside tests are meaningful).
    bool closed() const { return closed_; }
    // +1 when face windings point out of the enclosed volume (or for an open mesh), -1 when inward.
    double orientation() const { return orientation_; }

    // The area-weighted normal of the surface around the closest point to `point`: the faces reachable
    // from the closest face through shared edges whose centroids lie within `radiusMm` of it, so the
    // far side of thin bone (orbit walls, nasal aperture) does not cancel the near side; oriented out of
    // the skull. Falls back to the closest face's normal where the sum cancels.
    Vec3 stableNormal(const Vec3& point, double radiusMm) const;

    // Unit outward normal and area (mm²) of face f.
    const Vec3& faceNormal(int f) const { return faceNormals_[f]; }
    double faceArea(int f) const { return faceAreas_[f]; }

  private:
    mesh::TriangleMesh mesh_;
    raycast::RayScene scene_;
    std::vector<Vec3> faceNormals_;
    std::vector<double> faceAreas_;
    std::vector<std::array<int, 3>> neighbours_;  // across edge (k, k+1), -1 on a boundary or a non-manifold edge
    bool closed_ = false;
    double orientation_ = 1.0;
};

}  // namespace likeness::forensic

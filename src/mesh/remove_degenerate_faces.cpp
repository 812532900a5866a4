#include "mesh/remove_degenerate_faces.h"

#include <algorithm>

namespace likeness::mesh {

std::size_t removeDegenerateFaces(TriangleMesh& mesh, double minArea) {
    const std::size_t before = mesh.faces.size();
    const auto degenerate = [&](const Eigen::Vector3i& f) {
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) return true;
        const Vec3& a = mesh.positions[f[0]];
        const double area = 0.5 * (mesh.positions[f[1]] - a).cross(mesh.positions[f[2]] - a).norm();
        return area <= minArea;
    };
    mesh.faces.erase(std::remove_if(mesh.faces.begin(), mesh.faces.end(), degenerate), mesh.faces.end());
    return before - mesh.faces.size();
}

}  // namespace likeness::mesh

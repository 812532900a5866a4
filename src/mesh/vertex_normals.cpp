// G. Thürmer, C. A. Wüthrich, "Computing vertex normals from polygonal facets", Journal of
// Graphics Tools 3(1), 1998: N(v) = normalize( sum over faces f at v of  alpha_f(v) * n_f ),
// alpha_f(v) the interior angle of f at v and n_f the unit normal of f.
#include "mesh/vertex_normals.h"

#include <algorithm>
#include <cmath>

namespace likeness::mesh {

void computeAngleWeightedNormals(TriangleMesh& mesh) {
    mesh.normals.assign(mesh.positions.size(), Vec3::Zero());
    for (const auto& f : mesh.faces) {
        const Vec3 n = (mesh.positions[f[1]] - mesh.positions[f[0]]).cross(mesh.positions[f[2]] - mesh.positions[f[0]]);
        const double len = n.norm();
        if (!(len > 0.0)) continue;
        const Vec3 unit = n / len;
        for (int k = 0; k < 3; ++k) {
            const Vec3 e1 = mesh.positions[f[(k + 1) % 3]] - mesh.positions[f[k]];
            const Vec3 e2 = mesh.positions[f[(k + 2) % 3]] - mesh.positions[f[k]];
            const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));  // robust for small angles
            mesh.normals[f[k]] += angle * unit;
        }
    }
    for (Vec3& n : mesh.normals) {
        const double len = n.norm();
        n = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
    }
}

}  // namespace likeness::mesh

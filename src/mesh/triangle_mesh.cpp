#include "mesh/triangle_mesh.h"

#include <string>

#include "core/error.h"

namespace likeness::mesh {

AxisBox TriangleMesh::bounds() const {
    AxisBox box;
    for (const Vec3& p : positions) box.extend(p);
    return box;
}

double TriangleMesh::area() const {
    double a = 0.0;
    for (const auto& f : faces)
        a += 0.5 * (positions[f[1]] - positions[f[0]]).cross(positions[f[2]] - positions[f[0]]).norm();
    return a;
}

double TriangleMesh::signedVolume() const {
    double v = 0.0;
    for (const auto& f : faces) v += positions[f[0]].dot(positions[f[1]].cross(positions[f[2]]));
    return v / 6.0;
}

void TriangleMesh::computeVertexNormals() {
    normals.assign(positions.size(), Vec3::Zero());
    for (const auto& f : faces) {
        const Vec3 n = (positions[f[1]] - positions[f[0]]).cross(positions[f[2]] - positions[f[0]]);
        for (int k = 0; k < 3; ++k) normals[f[k]] += n;
    }
    for (Vec3& n : normals) {
        const double len = n.norm();
        n = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
    }
}

void TriangleMesh::validate(const std::string& context) const {
    if (!normals.empty() && normals.size() != positions.size())
        throw Error(context + ": " + std::to_string(normals.size()) + " normals for " +
                    std::to_string(positions.size()) + " vertices");
    if (!uvs.empty() && uvs.size() != positions.size())
        throw Error(context + ": " + std::to_string(uvs.size()) + " (u,v) pairs for " +
                    std::to_string(positions.size()) + " vertices");
    if (!colors.empty() && colors.size() != positions.size())
        throw Error(context + ": " + std::to_string(colors.size()) + " colours for " +
                    std::to_string(positions.size()) + " vertices");
    const auto n = static_cast<long long>(positions.size());
    for (std::size_t i = 0; i < faces.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (faces[i][k] < 0 || faces[i][k] >= n)
                throw Error(context + ": face " + std::to_string(i) + " refers to vertex " +
                            std::to_string(faces[i][k]) + " of " + std::to_string(n));
}

void TriangleMesh::requireFiniteForWriting(const std::string& path) const {
    for (std::size_t i = 0; i < positions.size(); ++i)
        if (!positions[i].allFinite())
            throwFileError(path, "vertex " + std::to_string(i) + " of " + std::to_string(positions.size()) +
                                     " is not finite; nothing was written (the computation that made it failed)");
}

}  // namespace likeness::mesh

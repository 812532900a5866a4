#include "mesh/weld_vertices.h"

#include <cassert>
#include <cmath>
#include <unordered_map>

namespace likeness::mesh {
namespace {

struct CellKey {
    long long x, y, z;
    bool operator==(const CellKey&) const = default;
};

struct CellHash {
    std::size_t operator()(const CellKey& k) const {
        return static_cast<std::size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
};

struct ExactHash {
    std::size_t operator()(const Vec3& p) const {
        std::size_t h = 0;
        for (int k = 0; k < 3; ++k) h = h * 1000003u ^ std::hash<double>()(p[k] == 0.0 ? 0.0 : p[k]);
        return h;
    }
};

struct ExactEqual {
    bool operator()(const Vec3& a, const Vec3& b) const { return a == b; }
};

}  // namespace

std::size_t weldVertices(TriangleMesh& mesh, double tolerance) {
    assert(tolerance >= 0.0);
    const std::size_t n = mesh.positions.size();
    std::vector<int> target(n);  // old vertex -> new vertex
    std::vector<int> kept;       // new vertex -> old representative
    if (tolerance == 0.0) {
        std::unordered_map<Vec3, int, ExactHash, ExactEqual> seen;
        seen.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto [it, inserted] = seen.try_emplace(mesh.positions[i], static_cast<int>(kept.size()));
            if (inserted) kept.push_back(static_cast<int>(i));
            target[i] = it->second;
        }
    } else {
        // Grid of cell size `tolerance`: a partner within tolerance lies in one of the 27 neighbouring cells.
        std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
        grid.reserve(n);
        const auto cellOf = [&](const Vec3& p) {
            return CellKey{static_cast<long long>(std::floor(p.x() / tolerance)),
                           static_cast<long long>(std::floor(p.y() / tolerance)),
                           static_cast<long long>(std::floor(p.z() / tolerance))};
        };
        const double tol2 = tolerance * tolerance;
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3& p = mesh.positions[i];
            const CellKey c = cellOf(p);
            int found = -1;
            for (long long dx = -1; dx <= 1 && found < 0; ++dx)
                for (long long dy = -1; dy <= 1 && found < 0; ++dy)
                    for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
                        const auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
                        if (it == grid.end()) continue;
                        for (int j : it->second)
                            if ((mesh.positions[kept[j]] - p).squaredNorm() <= tol2) {
                                found = j;
                                break;
                            }
                    }
            if (found < 0) {
                found = static_cast<int>(kept.size());
                kept.push_back(static_cast<int>(i));
                grid[c].push_back(found);
            }
            target[i] = found;
        }
    }
    if (kept.size() == n) return 0;

    const bool hasNormals = mesh.normals.size() == n && n > 0;
    const bool hasUvs = mesh.uvs.size() == n && n > 0;
    std::vector<Vec3> positions(kept.size());
    std::vector<Vec3> normals(hasNormals ? kept.size() : 0, Vec3::Zero());
    std::vector<Vec2> uvs(hasUvs ? kept.size() : 0);
    for (std::size_t j = 0; j < kept.size(); ++j) {
        positions[j] = mesh.positions[kept[j]];
        if (hasUvs) uvs[j] = mesh.uvs[kept[j]];
    }
    if (hasNormals) {
        for (std::size_t i = 0; i < n; ++i) normals[target[i]] += mesh.normals[i];
        for (Vec3& v : normals) v = v.norm() > 0.0 ? Vec3(v.normalized()) : Vec3::Zero();
    }
    for (auto& f : mesh.faces)
        for (int k = 0; k < 3; ++k) f[k] = target[f[k]];
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.uvs = std::move(uvs);
    return n - kept.size();
}

}  // namespace likeness::mesh

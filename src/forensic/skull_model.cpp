#include "forensic/skull_model.h"

#include <algorithm>
#include <unordered_map>

#include "core/error.h"

namespace likeness::forensic {

SkullModel::SkullModel(mesh::TriangleMesh mesh) : mesh_(std::move(mesh)), scene_(mesh_) {
    const std::size_t faceCount = mesh_.faces.size();
    faceNormals_.resize(faceCount);
    faceAreas_.resize(faceCount);
    for (std::size_t f = 0; f < faceCount; ++f) {
        const Eigen::Vector3i& t = mesh_.faces[f];
        const Vec3 n =
            (mesh_.positions[t[1]] - mesh_.positions[t[0]]).cross(mesh_.positions[t[2]] - mesh_.positions[t[0]]);
        faceAreas_[f] = 0.5 * n.norm();
        faceNormals_[f] = faceAreas_[f] > 0 ? Vec3(n.normalized()) : Vec3::Zero();
    }
    // Edge (a, b) with a < b → the faces using it, as (face, edge slot).
    std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>> edges;
    edges.reserve(faceCount * 2);
    for (std::size_t f = 0; f < faceCount; ++f)
        for (int k = 0; k < 3; ++k) {
            const auto a = static_cast<std::uint64_t>(mesh_.faces[f][k]);
            const auto b = static_cast<std::uint64_t>(mesh_.faces[f][(k + 1) % 3]);
            edges[std::min(a, b) << 32 | std::max(a, b)].emplace_back(static_cast<int>(f), k);
        }
    neighbours_.assign(faceCount, {-1, -1, -1});
    closed_ = true;
    for (const auto& [key, uses] : edges) {
        if (uses.size() != 2) {
            closed_ = false;
            continue;
        }
        neighbours_[uses[0].first][uses[0].second] = uses[1].first;
        neighbours_[uses[1].first][uses[1].second] = uses[0].first;
    }
    orientation_ = closed_ && mesh_.signedVolume() < 0 ? -1.0 : 1.0;
}

Vec3 SkullModel::stableNormal(const Vec3& point, double radiusMm) const {
    const raycast::ClosestPoint c = scene_.closestPoint(point);
    const Vec3 seedNormal = orientation_ * faceNormals_[c.face];
    const double r2 = radiusMm * radiusMm;
    std::vector<int> stack{c.face};
    Vec3 sum = Vec3::Zero();
    double area = 0;
    auto centroid = [&](int f) {
        const Eigen::Vector3i& t = mesh_.faces[f];
        return Vec3((mesh_.positions[t[0]] + mesh_.positions[t[1]] + mesh_.positions[t[2]]) / 3.0);
    };
    // The region is small (a few hundred faces at 5 mm), so a hash set of visited faces is cheap.
    std::unordered_map<int, bool> seen{{c.face, true}};
    while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        sum += faceAreas_[f] * faceNormals_[f];
        area += faceAreas_[f];
        for (int g : neighbours_[f]) {
            if (g < 0 || seen.count(g)) continue;
            seen[g] = true;
            if ((centroid(g) - c.point).squaredNorm() <= r2) stack.push_back(g);
        }
    }
    sum *= orientation_;
    if (sum.norm() < 0.2 * area) return seedNormal;  // a blade seen edge-on: the sides cancel
    return sum.normalized();
}

}  // namespace likeness::forensic

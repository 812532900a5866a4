#include "mesh/remove_duplicate_faces.h"

#include <algorithm>
#include <array>
#include <set>

namespace likeness::mesh {

std::size_t removeDuplicateFaces(TriangleMesh& mesh) {
    std::set<std::array<int, 3>> seen;
    std::vector<Eigen::Vector3i> kept;
    kept.reserve(mesh.faces.size());
    for (const auto& f : mesh.faces) {
        std::array<int, 3> key{f[0], f[1], f[2]};
        std::sort(key.begin(), key.end());
        if (seen.insert(key).second) kept.push_back(f);
    }
    const std::size_t removed = mesh.faces.size() - kept.size();
    mesh.faces = std::move(kept);
    return removed;
}

}  // namespace likeness::mesh

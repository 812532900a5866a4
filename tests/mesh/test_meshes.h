#pragma once
// Small meshes shared by the mesh tests: a tetrahedron, an icosphere, a noisy sphere, and a
// temporary-file helper.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include <unistd.h>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh::test {

// A unit tetrahedron, outward oriented, with normals and (u,v).
inline TriangleMesh tetra() {
    TriangleMesh m;
    m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    m.uvs = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0.5, 0.5)};
    m.computeVertexNormals();
    return m;
}

// A closed, outward-oriented icosphere of `radius` mm: 20 * 4^levels faces.
inline TriangleMesh icosphere(int levels, double radius = 1.0) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    TriangleMesh m;
    m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    m.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
               {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        const auto midpoint = [&](int a, int b) {
            const auto key = std::make_pair(std::min(a, b), std::max(a, b));
            const auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            m.positions.push_back(0.5 * (m.positions[a] + m.positions[b]));
            return mid[key] = static_cast<int>(m.positions.size()) - 1;
        };
        std::vector<Eigen::Vector3i> faces;
        for (const auto& f : m.faces) {
            const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
            faces.insert(faces.end(), {{f[0], a, c}, {f[1], b, a}, {f[2], c, b}, {a, b, c}});
        }
        m.faces = std::move(faces);
    }
    for (Vec3& p : m.positions) p = radius * p.normalized();
    return m;
}

// `sphere` with every vertex moved radially by a uniform random amount in [-amplitude, amplitude].
inline TriangleMesh noisy(TriangleMesh sphere, double amplitude, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    for (Vec3& p : sphere.positions) p += u(rng) * p.normalized();
    return sphere;
}

// A path in the temporary folder, unique per test process.
inline std::string tempPath(const std::string& file) {
    return (std::filesystem::temp_directory_path() / ("likeness_mesh_" + std::to_string(::getpid()) + "_" + file))
        .string();
}

}  // namespace likeness::mesh::test

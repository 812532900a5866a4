#pragma once
// Shared by the growth tests: spheres, a one-landmark set, temporary files, and file writing.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "../raycast/raycast_fixtures.h"
#include "growth/growth_landmark.h"
#include "growth/growth_weights.h"

namespace likeness::growth::test {

// An outward icosphere of `radius` mm around the origin (20 · 4^level faces).
inline mesh::TriangleMesh sphere(int level, double radius) {
    return likeness::testing::icosphere(level, radius);
}

// A landmark at `vertex` of `mesh`, at its mesh position at age 6 and displaced by `delta` at age 12.
inline GrowthLandmark landmarkAt(const mesh::TriangleMesh& mesh, int vertex, const Vec3& delta,
                                 const std::string& name = "apex") {
    const Vec3 p = mesh.positions[static_cast<std::size_t>(vertex)];
    return {name, vertex, {{6.0, p}, {12.0, p + delta}}, std::nullopt};
}

// A path in the temporary folder, unique per test process.
inline std::string tempPath(const std::string& file) {
    return (std::filesystem::temp_directory_path() / ("likeness_growth_" + std::to_string(::getpid()) + "_" + file))
        .string();
}

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

}  // namespace likeness::growth::test

#pragma once
// Analytic volumes, scratch files and a mesh component count shared by the volume tests.

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <string>

#include "mesh/triangle_mesh.h"
#include "volume/volume.h"

namespace likeness::testing {

// A volume whose voxel values are f(world point), for a grid centred on the world origin.
inline volume::Volume sampledVolume(const Vec3i& dims, const Vec3& spacing,
                                    const std::function<double(const Vec3&)>& f) {
    const Vec3 origin = -0.5 * spacing.cwiseProduct((dims - Vec3i::Ones()).cast<double>());
    volume::Volume v(dims, spacing, origin);
    for (int k = 0; k < v.nz(); ++k)
        for (int j = 0; j < v.ny(); ++j)
            for (int i = 0; i < v.nx(); ++i) v.at(i, j, k) = static_cast<float>(f(v.indexToWorld(Vec3(i, j, k))));
    return v;
}

// r - |p - c| : positive inside a ball of radius r (mm) around c.
inline std::function<double(const Vec3&)> ball(double r, const Vec3& c = Vec3::Zero()) {
    return [=](const Vec3& p) { return r - (p - c).norm(); };
}

// Number of connected pieces of a mesh (faces sharing a vertex are connected).
inline int meshComponentCount(const mesh::TriangleMesh& m) {
    std::vector<int> parent(m.vertexCount());
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int a) { return parent[a] == a ? a : parent[a] = find(parent[a]); };
    for (const auto& f : m.faces)
        for (int k = 1; k < 3; ++k) parent[find(f[k])] = find(f[0]);
    std::vector<char> used(m.vertexCount(), 0);
    for (const auto& f : m.faces) used[f[0]] = 1;
    int count = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        count += used[v] && find(static_cast<int>(v)) == static_cast<int>(v);
    return count;
}

// A fresh scratch folder for one test, removed at destruction.
struct ScratchDir {
    std::filesystem::path path;
    explicit ScratchDir(const std::string& name)
        : path(std::filesystem::temp_directory_path() / ("likeness_volume_" + name + "_" + std::to_string(getpid()))) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~ScratchDir() { std::filesystem::remove_all(path); }
    std::string file(const std::string& name) const { return (path / name).string(); }
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(file(name), std::ios::binary) << bytes;
        return file(name);
    }
};

// Big- or little-endian bytes of 16-bit values.
inline std::string int16Bytes(const std::vector<int>& values, bool bigEndian) {
    std::string s;
    for (int v : values) {
        const auto u = static_cast<unsigned short>(static_cast<short>(v));
        const char lo = static_cast<char>(u & 0xff), hi = static_cast<char>(u >> 8);
        s += bigEndian ? hi : lo;
        s += bigEndian ? lo : hi;
    }
    return s;
}

}  // namespace likeness::testing

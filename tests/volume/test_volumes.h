#pragma once
// Analytic volumes, scratch files and a mesh component count shared by the volume tests.

#include <sys/resource.h>
#include <unistd.h>
#include <zlib.h>
#include <algorithm>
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

// Caps this process's address space at its current size + `extraBytes` while alive: a reader that
// would allocate gigabytes then fails fast with std::bad_alloc instead of eating the machine's memory.
// Under AddressSanitizer, which reserves terabytes of shadow and dies rather than throw when a mapping
// fails, it does nothing: the plain build's run of the same tests keeps the cap.
struct AddressSpaceLimit {
    rlimit saved{};
    explicit AddressSpaceLimit(std::size_t extraBytes) {
#ifdef __SANITIZE_ADDRESS__
        (void)extraBytes;
        return;
#endif
        getrlimit(RLIMIT_AS, &saved);
        std::size_t pages = 0;
        std::ifstream("/proc/self/statm") >> pages;
        rlimit capped = saved;
        capped.rlim_cur = static_cast<rlim_t>(pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) + extraBytes);
        if (saved.rlim_max != RLIM_INFINITY && capped.rlim_cur > saved.rlim_max) capped.rlim_cur = saved.rlim_max;
        setrlimit(RLIMIT_AS, &capped);
    }
    ~AddressSpaceLimit() {
#ifndef __SANITIZE_ADDRESS__
        setrlimit(RLIMIT_AS, &saved);
#endif
    }
    AddressSpaceLimit(const AddressSpaceLimit&) = delete;
    AddressSpaceLimit& operator=(const AddressSpaceLimit&) = delete;
};

// A gzip stream of `zeros` zero bytes followed by `tail`, compressed chunk by chunk (a gigabyte of
// zeros costs about 4.5 MB and never sits in memory; level 1 keeps it fast).
inline std::string gzipZeros(std::size_t zeros, const std::string& tail = {}) {
    z_stream zs{};
    deflateInit2(&zs, 1, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY);  // 16: gzip header
    const std::string chunk(1 << 20, '\0');
    std::string out;
    char buffer[1 << 16];
    auto pump = [&](const char* data, std::size_t n, int flush) {
        zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
        zs.avail_in = static_cast<uInt>(n);
        do {
            zs.next_out = reinterpret_cast<Bytef*>(buffer);
            zs.avail_out = sizeof buffer;
            deflate(&zs, flush);
            out.append(buffer, sizeof buffer - zs.avail_out);
        } while (zs.avail_out == 0 || (flush == Z_FINISH && zs.avail_in > 0));
    };
    for (std::size_t done = 0; done < zeros; done += chunk.size())
        pump(chunk.data(), std::min(chunk.size(), zeros - done), Z_NO_FLUSH);
    pump(tail.data(), tail.size(), Z_FINISH);
    deflateEnd(&zs);
    return out;
}

// An Inrimage header padded to 256 bytes, as CGAL writes it.
inline std::string inrHeader(const std::string& fields) {
    std::string h = "#INRIMAGE-4#{\n" + fields;
    h += std::string(256 - 4 - h.size(), '\n');
    return h + "##}\n";
}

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

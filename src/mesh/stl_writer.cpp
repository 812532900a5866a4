#include "mesh/stl_writer.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <ostream>

namespace likeness::mesh {
namespace {

template <typename T>
void put(std::ostream& out, T value) {
    static_assert(std::endian::native == std::endian::little, "STL writer assumes a little-endian host");
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.write(bytes, sizeof(T));
}

}  // namespace

void writeStl(std::ostream& out, const TriangleMesh& mesh) {
    char header[80] = {};
    std::strncpy(header, "binary STL written by Likeness; units mm", sizeof header - 1);
    out.write(header, sizeof header);
    put(out, static_cast<std::uint32_t>(mesh.faces.size()));
    for (const auto& f : mesh.faces) {
        const Vec3 &a = mesh.positions[f[0]], &b = mesh.positions[f[1]], &c = mesh.positions[f[2]];
        const Vec3 cross = (b - a).cross(c - a);
        const Vec3 n = cross.norm() > 0.0 ? Vec3(cross.normalized()) : Vec3::Zero();
        for (const Vec3* v : {&n, &a, &b, &c})
            for (int k = 0; k < 3; ++k) put(out, static_cast<float>((*v)[k]));
        put(out, static_cast<std::uint16_t>(0));
    }
}

}  // namespace likeness::mesh

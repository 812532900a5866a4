#include "mesh/ply_writer.h"

#include <bit>
#include <cstring>
#include <ostream>

namespace likeness::mesh {
namespace {

template <typename T>
void put(std::ostream& out, T value) {
    static_assert(std::endian::native == std::endian::little, "PLY binary writer assumes a little-endian host");
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.write(bytes, sizeof(T));
}

}  // namespace

void writePly(std::ostream& out, const TriangleMesh& mesh, const PlyWriteOptions& options) {
    const bool normals = options.withNormals && mesh.normals.size() == mesh.positions.size() && !mesh.normals.empty();
    const bool uvs = options.withUvs && mesh.uvs.size() == mesh.positions.size() && !mesh.uvs.empty();
    const bool colors = options.withColors && mesh.colors.size() == mesh.positions.size() && !mesh.colors.empty();
    out << "ply\nformat " << (options.binary ? "binary_little_endian" : "ascii") << " 1.0\n";
    out << "comment units mm\ncomment written by Likeness\n";
    out << "element vertex " << mesh.positions.size() << "\n";
    out << "property float x\nproperty float y\nproperty float z\n";
    if (normals) out << "property float nx\nproperty float ny\nproperty float nz\n";
    if (uvs) out << "property float u\nproperty float v\n";
    if (colors) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    std::vector<const VertexScalar*> scalars;
    for (const VertexScalar& s : mesh.scalars)
        if (s.values.size() == mesh.positions.size()) {
            scalars.push_back(&s);
            out << "property float " << s.name << "\n";
        }
    out << "element face " << mesh.faces.size() << "\n";
    out << "property list uchar int vertex_indices\nend_header\n";
    if (options.binary) {
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            for (int k = 0; k < 3; ++k) put(out, static_cast<float>(mesh.positions[i][k]));
            if (normals)
                for (int k = 0; k < 3; ++k) put(out, static_cast<float>(mesh.normals[i][k]));
            if (uvs)
                for (int k = 0; k < 2; ++k) put(out, static_cast<float>(mesh.uvs[i][k]));
            if (colors)
                for (int k = 0; k < 3; ++k) put(out, static_cast<unsigned char>(mesh.colors[i][k]));
            for (const VertexScalar* s : scalars) put(out, s->values[i]);
        }
        for (const auto& f : mesh.faces) {
            put(out, static_cast<unsigned char>(3));
            for (int k = 0; k < 3; ++k) put(out, static_cast<std::int32_t>(f[k]));
        }
    } else {
        out.precision(9);
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const Vec3& p = mesh.positions[i];
            out << p.x() << ' ' << p.y() << ' ' << p.z();
            if (normals) out << ' ' << mesh.normals[i].x() << ' ' << mesh.normals[i].y() << ' ' << mesh.normals[i].z();
            if (uvs) out << ' ' << mesh.uvs[i].x() << ' ' << mesh.uvs[i].y();
            if (colors)
                for (int k = 0; k < 3; ++k) out << ' ' << static_cast<int>(mesh.colors[i][k]);
            for (const VertexScalar* s : scalars) out << ' ' << s->values[i];
            out << '\n';
        }
        for (const auto& f : mesh.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    }
}

}  // namespace likeness::mesh

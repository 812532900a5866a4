#include "mesh/obj_writer.h"

#include <ostream>

namespace likeness::mesh {

void writeObj(std::ostream& out, const TriangleMesh& mesh) {
    const bool normals = !mesh.normals.empty() && mesh.normals.size() == mesh.positions.size();
    const bool uvs = !mesh.uvs.empty() && mesh.uvs.size() == mesh.positions.size();
    out << "# written by Likeness; units mm\n";
    out.precision(10);
    for (const Vec3& p : mesh.positions) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    if (uvs)
        for (const Vec2& t : mesh.uvs) out << "vt " << t.x() << ' ' << t.y() << '\n';
    if (normals)
        for (const Vec3& n : mesh.normals) out << "vn " << n.x() << ' ' << n.y() << ' ' << n.z() << '\n';
    for (const auto& f : mesh.faces) {
        out << 'f';
        for (int k = 0; k < 3; ++k) {
            const int i = f[k] + 1;
            out << ' ' << i;
            if (uvs && normals)
                out << '/' << i << '/' << i;
            else if (uvs)
                out << '/' << i;
            else if (normals)
                out << "//" << i;
        }
        out << '\n';
    }
}

}  // namespace likeness::mesh

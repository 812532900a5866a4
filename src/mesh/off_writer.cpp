#include "mesh/off_writer.h"

#include <ostream>

namespace likeness::mesh {

void writeOff(std::ostream& out, const TriangleMesh& mesh) {
    out << "OFF\n# written by Likeness; units mm\n" << mesh.positions.size() << ' ' << mesh.faces.size() << " 0\n";
    out.precision(10);
    for (const Vec3& p : mesh.positions) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for (const auto& f : mesh.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

}  // namespace likeness::mesh

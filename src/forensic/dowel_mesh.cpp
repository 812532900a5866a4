#include "forensic/dowel_mesh.h"

#include <cmath>

namespace likeness::forensic {

mesh::TriangleMesh dowelMesh(const std::vector<Vec3>& bases, const std::vector<Vec3>& tips, double radiusMm) {
    mesh::TriangleMesh m;
    constexpr int kSides = 6;
    for (std::size_t i = 0; i < bases.size() && i < tips.size(); ++i) {
        const Vec3 axis = tips[i] - bases[i];
        if (axis.norm() < 1e-6) continue;
        const Vec3 w = axis.normalized(), a = w.unitOrthogonal(), b = w.cross(a);
        const int first = static_cast<int>(m.positions.size());
        for (const Vec3& end : {bases[i], tips[i]})
            for (int k = 0; k < kSides; ++k) {
                const double t = 2 * M_PI * k / kSides;
                m.positions.push_back(end + radiusMm * (std::cos(t) * a + std::sin(t) * b));
            }
        m.positions.push_back(bases[i]);
        m.positions.push_back(tips[i]);
        const int baseCentre = first + 2 * kSides, tipCentre = baseCentre + 1;
        for (int k = 0; k < kSides; ++k) {
            const int k1 = (k + 1) % kSides;
            const int b0 = first + k, b1 = first + k1, t0 = first + kSides + k, t1 = first + kSides + k1;
            m.faces.emplace_back(b0, b1, t1);
            m.faces.emplace_back(b0, t1, t0);
            m.faces.emplace_back(baseCentre, b1, b0);
            m.faces.emplace_back(tipCentre, t0, t1);
        }
    }
    m.computeVertexNormals();
    return m;
}

}  // namespace likeness::forensic

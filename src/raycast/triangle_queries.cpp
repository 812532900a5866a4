// Möller & Trumbore, "Fast, minimum storage ray-triangle intersection", JGT 2(1), 1997:
//   [t u v] = 1 / (P . e1) [Q . e2, P . s, Q . d], e1 = p1-p0, e2 = p2-p0, s = o-p0, P = d x e2, Q = s x e1.
// Ericson, "Real-Time Collision Detection" (2005), 5.1.5 ClosestPtPointTriangle: classify q against the
// Voronoi regions of the vertices, edges and face of the triangle.
#include "raycast/triangle_queries.h"

#include <algorithm>
#include <cmath>

namespace likeness::raycast {

std::optional<TriangleRayHit> intersectTriangle(const Vec3& origin, const Vec3& direction, const Vec3& p0,
                                                const Vec3& p1, const Vec3& p2, bool requireInside) {
    const Vec3 e1 = p1 - p0;
    const Vec3 e2 = p2 - p0;
    const Vec3 P = direction.cross(e2);
    const double det = e1.dot(P);
    // Relative test: |det| = |d . (e1 x e2)|, compared with the magnitudes it is made of.
    if (!(std::abs(det) > 1e-14 * direction.norm() * e1.norm() * e2.norm())) return std::nullopt;
    const double inv = 1.0 / det;
    const Vec3 s = origin - p0;
    const double u = s.dot(P) * inv;
    const Vec3 Q = s.cross(e1);
    const double v = direction.dot(Q) * inv;
    if (requireInside && (u < 0.0 || v < 0.0 || u + v > 1.0)) return std::nullopt;
    return TriangleRayHit{e2.dot(Q) * inv, Vec2(u, v)};
}

Vec2 closestPointOnTriangle(const Vec3& q, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    const Vec3 ab = p1 - p0;
    const Vec3 ac = p2 - p0;
    const Vec3 ap = q - p0;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return Vec2(0.0, 0.0);  // vertex p0

    const Vec3 bp = q - p1;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return Vec2(1.0, 0.0);  // vertex p1

    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {  // edge p0p1
        const double denom = d1 - d3;
        return Vec2(denom > 0.0 ? d1 / denom : 0.0, 0.0);
    }

    const Vec3 cp = q - p2;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return Vec2(0.0, 1.0);  // vertex p2

    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {  // edge p0p2
        const double denom = d2 - d6;
        return Vec2(0.0, denom > 0.0 ? d2 / denom : 0.0);
    }

    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {  // edge p1p2
        const double denom = (d4 - d3) + (d5 - d6);
        const double w = denom > 0.0 ? (d4 - d3) / denom : 0.0;
        return Vec2(1.0 - w, w);
    }

    const double sum = va + vb + vc;  // inside the face
    if (!(sum > 0.0)) return Vec2(0.0, 0.0);
    const double v = vb / sum;
    const double w = vc / sum;
    return Vec2(std::clamp(v, 0.0, 1.0), std::clamp(w, 0.0, 1.0));
}

Vec3 triangleNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    const Vec3 n = (p1 - p0).cross(p2 - p0);
    const double len = n.norm();
    return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

}  // namespace likeness::raycast

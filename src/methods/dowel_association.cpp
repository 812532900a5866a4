#include "methods/dowel_association.h"

#include <cmath>

#include "raycast/ray_scene.h"

namespace likeness::methods {
namespace {

// (u,v) at barycentric (b1, b2) of face f, unwrapping u across the periodic seam and ignoring the pole's
// arbitrary u.
Vec2 interpolateUv(const mesh::TriangleMesh& m, int f, const Vec2& b) {
    const Eigen::Vector3i& t = m.faces[f];
    std::array<Vec2, 3> uv{m.uvs[t[0]], m.uvs[t[1]], m.uvs[t[2]]};
    const std::array<double, 3> w{1 - b.x() - b.y(), b.x(), b.y()};
    double lo = 1, hi = 0, sum = 0;
    int counted = 0;
    for (const Vec2& q : uv)
        if (q.y() < 1.0) {
            lo = std::min(lo, q.x());
            hi = std::max(hi, q.x());
        }
    for (Vec2& q : uv)
        if (hi - lo > 0.5 && q.x() < 0.5) q.x() += 1.0;
    for (const Vec2& q : uv)
        if (q.y() < 1.0) {
            sum += q.x();
            ++counted;
        }
    for (Vec2& q : uv)
        if (q.y() >= 1.0 && counted > 0) q.x() = sum / counted;  // the crown pole
    Vec2 out = w[0] * uv[0] + w[1] * uv[1] + w[2] * uv[2];
    out.x() -= std::floor(out.x());
    out.y() = std::clamp(out.y(), 0.0, 1.0);
    return out;
}

}  // namespace

std::vector<Vec2> associateDowels(const mesh::TriangleMesh& head, const std::vector<Vec3>& tips,
                                  const std::vector<Vec3>& directions, std::vector<bool>* missed) {
    const raycast::RayScene scene(head);
    std::vector<Vec2> out(tips.size());
    if (missed) missed->assign(tips.size(), false);
    for (std::size_t i = 0; i < tips.size(); ++i) {
        raycast::Hit best;
        for (double sign : {1.0, -1.0}) {
            raycast::Ray ray;
            ray.origin = tips[i];
            ray.direction = sign * directions[i].normalized();
            const raycast::Hit h = scene.intersect(ray);
            if (h.hit && h.distance < best.distance) best = h;
        }
        if (best.hit) {
            out[i] = interpolateUv(head, best.face, best.barycentric);
            continue;
        }
        const raycast::ClosestPoint c = scene.closestPoint(tips[i]);
        out[i] = interpolateUv(head, c.face, c.barycentric);
        if (missed) (*missed)[i] = true;
    }
    return out;
}

}  // namespace likeness::methods

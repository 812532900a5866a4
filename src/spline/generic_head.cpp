#include "spline/generic_head.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace likeness::spline {

Vec3 headRingDirection(double u) {
    const double th = 2.0 * std::numbers::pi * u;
    return Vec3(-std::sin(th), 0.0, -std::cos(th));
}

std::pair<Vec3, Vec3> displacedPoint(const HierarchicalSurface& surface,
                                     const std::function<double(double, double)>& height, double u, double v) {
    auto point = [&](double uu, double vv) {
        const SurfacePoint sp = surface.evaluate(uu, vv);
        return Vec3(sp.position + height(uu, vv) * sp.normal);
    };
    const double h = 1e-5;
    const Vec3 pu = (point(u + h, v) - point(u - h, v)) / (2 * h);
    const Vec3 pv = (point(u, v + h) - point(u, v - h)) / (2 * h);
    return {point(u, v), pu.cross(pv).normalized()};
}

HierarchicalSurface makeGenericHead(const GenericHeadOptions& o) {
    SurfaceDomain d;
    d.cellsU = o.cellsU;
    d.cellsV = o.cellsV;
    d.periodicU = true;
    d.closedCrown = true;
    TensorSurface net(d);
    const double a = o.width / 2.0, b = o.height / 2.0, c = o.length / 2.0;
    const double psi0 = 2.3;  // polar angle (from the crown) where the head meets the neck
    for (int j = -1; j <= d.cellsV; ++j) {
        const double v = static_cast<double>(j) / d.cellsV;
        double y, rx, rz, zc;
        if (v >= o.neckFraction) {
            const double psi = psi0 * (1.0 - (v - o.neckFraction) / (1.0 - o.neckFraction));
            y = b * std::cos(psi);
            rx = a * std::sin(psi);
            rz = c * std::sin(psi);
            zc = 8.0 * std::sin(psi);  // the face sits slightly forward of the vault's centre
        } else {
            const double t = (o.neckFraction - v) / o.neckFraction;  // 0 at the junction, 1 at the base
            y = b * std::cos(psi0) - t * o.neckLength;
            rx = a * std::sin(psi0) * (1.0 - 0.1 * t);
            rz = c * std::sin(psi0) * (1.0 - 0.15 * t);
            zc = 8.0 * std::sin(psi0) - 12.0 * t;
        }
        for (int i = 0; i < d.cellsU; ++i) {
            const double th = 2.0 * std::numbers::pi * i / d.cellsU;
            net.controlPoint(i, j) = Vec3(-rx * std::sin(th), y, zc - rz * std::cos(th));
        }
    }
    return HierarchicalSurface(net);
}

}  // namespace likeness::spline

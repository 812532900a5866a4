// Surface sampling by uniform sub-triangulation (midpoint quadrature with area weights) and signed
// closest-point distances through raycast::RayScene.
#include "evaluation/surface_distance.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"

namespace likeness::evaluation {

namespace {
// At most this many samples per spacing² of a triangle's area (n² ≤ 8 area / spacing², rounded up): a
// triangle up to about 4 times longer than wide is split by its longest edge alone.
constexpr double kMaxSamplesPerArea = 8.0;
}  // namespace

SurfaceSamples sampleSurface(const mesh::TriangleMesh& mesh, const SurfaceSampleOptions& options) {
    if (!(options.spacing > 0.0)) throw Error("surface sampling: spacing must be positive");
    SurfaceSamples s;
    for (const Vec3i& f : mesh.faces) {
        const Vec3& a = mesh.positions[static_cast<std::size_t>(f[0])];
        const Vec3& b = mesh.positions[static_cast<std::size_t>(f[1])];
        const Vec3& c = mesh.positions[static_cast<std::size_t>(f[2])];
        const Vec3 cross = (b - a).cross(c - a);
        const double area = 0.5 * cross.norm();
        if (!(area > 0.0)) continue;
        const Vec3 normal = cross.normalized();
        const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
        // A sliver's split follows its area, not its length (n² samples for a 200 mm hair of a triangle).
        const double byLength = std::ceil(longest / options.spacing);
        const double byArea = std::ceil(std::sqrt(kMaxSamplesPerArea * area) / options.spacing);
        const int n = static_cast<int>(std::clamp(std::min(byLength, byArea), 1.0, double(options.maxSplit)));
        const double weight = area / (static_cast<double>(n) * n);
        const Vec3 du = (b - a) / n, dv = (c - a) / n;
        // Sub-triangle (i, j) pointing like the face has its centroid at (i + 1/3, j + 1/3) in (du, dv) steps;
        // the inverted one between them at (i + 2/3, j + 2/3).
        for (int i = 0; i < n; ++i)
            for (int j = 0; i + j < n; ++j) {
                s.points.push_back(a + (i + 1.0 / 3.0) * du + (j + 1.0 / 3.0) * dv);
                s.normals.push_back(normal);
                s.areas.push_back(weight);
                if (i + j + 1 < n) {
                    s.points.push_back(a + (i + 2.0 / 3.0) * du + (j + 2.0 / 3.0) * dv);
                    s.normals.push_back(normal);
                    s.areas.push_back(weight);
                }
            }
    }
    return s;
}

SurfaceSamples selectSamples(const SurfaceSamples& samples, const std::vector<bool>& keep) {
    assert(keep.size() == samples.points.size());
    SurfaceSamples out;
    for (std::size_t i = 0; i < keep.size(); ++i) {
        if (!keep[i]) continue;
        out.points.push_back(samples.points[i]);
        out.normals.push_back(samples.normals[i]);
        out.areas.push_back(samples.areas[i]);
    }
    return out;
}

std::vector<double> signedDistances(const SurfaceSamples& samples, const raycast::RayScene& target, SignFrom sign) {
    const std::vector<raycast::ClosestPoint> closest = target.closestPoints(samples.points);
    std::vector<double> d(closest.size());
    for (std::size_t i = 0; i < closest.size(); ++i) {
        const raycast::ClosestPoint& c = closest[i];
        const double side = sign == SignFrom::SampleNormal ? (c.point - samples.points[i]).dot(samples.normals[i])
                                                           : (samples.points[i] - c.point).dot(c.normal);
        d[i] = side < 0.0 ? -c.distance : c.distance;
    }
    return d;
}

}  // namespace likeness::evaluation

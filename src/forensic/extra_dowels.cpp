// Seed 000, "Computerized Three-Dimensional Craniofacial Reconstruction from Skulls Based on Landmarks",
// IV.A (regular subdivision of the reference triangles), IV.B (projection with d < d_max; edge points
// along n1 + n2, eq. 2), IV.C (eq. 4–8 inside a triangle, 9–12 on an edge). The barycentric weights are
// those of the point before projection, which equal the area ratios of eq. 6–8 in the triangle's plane.
#include "forensic/extra_dowels.h"

#include <cmath>
#include <map>

namespace likeness::forensic {
namespace {

struct Candidate {
    Vec3 point;
    Vec3 axis;  // projection direction (unit)
    std::array<int, 3> from;
    std::array<double, 3> weights;
};

}  // namespace

std::vector<ExtraDowel> generateExtraDowels(const SkullModel& skull, const std::vector<Dowel>& standard,
                                            const std::vector<std::array<int, 3>>& triangles,
                                            const ExtraDowelOptions& options, ExtraDowelReport* report) {
    const int n = std::max(options.segments, 1);
    // Triangle normals, oriented like the dowels standing on their corners.
    std::vector<Vec3> normals;
    for (const auto& t : triangles) {
        const Vec3& a = standard[t[0]].position;
        Vec3 nrm = (standard[t[1]].position - a).cross(standard[t[2]].position - a);
        const Vec3 mean = standard[t[0]].direction + standard[t[1]].direction + standard[t[2]].direction;
        if (nrm.dot(mean) < 0) nrm = -nrm;
        normals.push_back(nrm.norm() > 0 ? Vec3(nrm.normalized()) : Vec3(mean.normalized()));
    }
    std::vector<Candidate> candidates;
    std::map<std::pair<int, int>, Vec3> edgeAxis;  // sum of the normals of the triangles on the edge
    for (std::size_t k = 0; k < triangles.size(); ++k)
        for (int e = 0; e < 3; ++e) {
            const int a = triangles[k][e], b = triangles[k][(e + 1) % 3];
            auto [it, fresh] = edgeAxis.try_emplace({std::min(a, b), std::max(a, b)}, Vec3::Zero());
            it->second += normals[k];
        }
    for (std::size_t k = 0; k < triangles.size(); ++k) {
        const auto& t = triangles[k];
        for (int i = 1; i < n; ++i)
            for (int j = 1; i + j < n; ++j) {
                const std::array<double, 3> w{double(n - i - j) / n, double(i) / n, double(j) / n};
                const Vec3 p =
                    w[0] * standard[t[0]].position + w[1] * standard[t[1]].position + w[2] * standard[t[2]].position;
                candidates.push_back({p, normals[k], t, w});
            }
    }
    for (const auto& [edge, axis] : edgeAxis)
        for (int i = 1; i < n; ++i) {
            const double s = double(i) / n;
            const Vec3 p = (1 - s) * standard[edge.first].position + s * standard[edge.second].position;
            candidates.push_back({p, axis.normalized(), {edge.first, edge.second, edge.first}, {1 - s, s, 0.0}});
        }

    ExtraDowelReport counts;
    counts.candidates = static_cast<int>(candidates.size());
    std::vector<ExtraDowel> out;
    for (const Candidate& c : candidates) {
        // The nearest skull along the projection line, either way, within d_max.
        raycast::Hit best;
        for (double sign : {1.0, -1.0}) {
            raycast::Ray ray;
            ray.origin = c.point;
            ray.direction = sign * c.axis;
            ray.tFar = options.maxProjectionMm;
            const raycast::Hit h = skull.scene().intersect(ray);
            if (h.hit && h.distance < best.distance) best = h;
        }
        if (!best.hit) {
            ++counts.droppedNoBone;
            continue;
        }
        Vec3 direction = Vec3::Zero();
        for (int k = 0; k < 3; ++k) direction += c.weights[k] * standard[c.from[k]].direction;
        direction.normalize();
        const Vec3 skullNormal = skull.stableNormal(best.point, options.normalRadiusMm);
        if (skullNormal.dot(direction) < std::cos(options.maxTurnDeg * M_PI / 180.0)) {
            ++counts.droppedTurned;
            continue;
        }
        ExtraDowel x;
        x.dowel.position = best.point;
        x.dowel.direction = direction;
        x.dowel.hasDirection = true;
        x.dowel.set = "extra";
        x.from = c.from;
        x.weights = c.weights;
        out.push_back(x);
    }
    if (report) *report = counts;
    return out;
}

double blendedDepth(const ExtraDowel& extra, const std::vector<double>& standardDepths) {
    double depth = 0;
    for (int k = 0; k < 3; ++k) depth += extra.weights[k] * standardDepths[extra.from[k]];
    return depth;
}

}  // namespace likeness::forensic

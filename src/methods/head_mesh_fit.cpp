// Least-squares fit of a hierarchical B-spline head to a head mesh (see head_mesh_fit.h for the
// parameterisation and the objective). Levels are fitted coarse to fine; each level's unknowns are the
// world displacements of its control points (HierarchicalSurface::dofStencil), so one linear solve per
// level is exact for level 0 and a Gauss-Newton step for finer levels, whose offsets live in frames
// that coarser edits rotate.
#include "methods/head_mesh_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>

#include <tbb/parallel_for.h>

#include "core/error.h"
#include "core/log.h"
#include "core/stopwatch.h"
#include "methods/head_level_system.h"
#include "raycast/ray_scene.h"
#include "spline/closest_parameter.h"
#include "spline/generic_head.h"
#include "spline/tessellate.h"

namespace likeness::methods {
namespace {


// The ray of sample (u,v) (see the header).
raycast::Ray sampleRay(const HeadMeshFitOptions& o, double yBottom, double u, double v) {
    const double cone = o.coneDegrees * std::numbers::pi / 180.0;
    raycast::Ray ray;
    double elevation = -cone;
    ray.origin = o.centre;
    if (v <= o.neckShare) {
        ray.origin.y() = yBottom + (v / o.neckShare) * (o.centre.y() - yBottom);
    } else {
        elevation = -cone + (v - o.neckShare) / (1.0 - o.neckShare) * (0.5 * std::numbers::pi + cone);
    }
    ray.direction = std::cos(elevation) * spline::headRingDirection(u) + std::sin(elevation) * Vec3::UnitY();
    return ray;
}

// One least-squares solve for the unknowns of `level` (objective in the header); applies the result.
void fitLevel(spline::HierarchicalSurface& s, int level, const std::vector<Vec2>& uv, const std::vector<Vec3>& p,
              const HeadMeshFitOptions& o) {
    const HeadLevelSystem sys = headLevelSystem(s, level, uv, o.smoothness, o.damping);
    if (sys.empty()) return;
    const int n = sys.unknowns;
    const spline::TensorSurface& flat = s.flattened();
    Eigen::MatrixXd residual(sys.sampleOfRow.size(), 3);
    for (std::size_t r = 0; r < sys.sampleOfRow.size(); ++r) {
        const int i = sys.sampleOfRow[r];
        residual.row(r) = (p[i] - flat.evaluatePosition(uv[i].x(), uv[i].y())).transpose();
    }
    Eigen::MatrixXd current;
    if (level > 0) {
        // Finer levels: the membrane acts on the level's whole contribution (current + d), so where no
        // data reach (below the neck opening) the detail fades smoothly instead of drifting.
        const spline::TensorSurface contribution = s.levelContribution(level);
        const auto points = s.activeControlPoints(level);
        current.resize(n, 3);
        for (int k = 0; k < n; ++k) current.row(k) = contribution.controlPoint(points[k][0], points[k][1]).transpose();
    }
    const Eigen::MatrixXd x = sys.solve(residual, level > 0 ? &current : nullptr);
    std::vector<int> dofs(n);
    std::vector<Vec3> deltas(n);
    for (int k = 0; k < n; ++k) {
        dofs[k] = k;
        deltas[k] = x.row(k).transpose();
    }
    s.addDisplacements(level, dofs, deltas);
}

double distanceToBox(const FaceBox& f, const Vec3& p) {
    const double dz = std::max(0.0, f.minZ - p.z());
    const double dy = std::max({0.0, f.minY - p.y(), p.y() - f.maxY});
    return std::hypot(dy, dz);
}

// Cells of `level` near the face (centre within the margin of the box), inside level `level`'s region.
std::vector<std::array<int, 2>> faceCells(const spline::HierarchicalSurface& s, int level,
                                          const HeadMeshFitOptions& o) {
    const spline::SurfaceDomain& d = s.domain(level);
    std::set<std::array<int, 2>> region;
    if (level > 0)
        for (const auto& c : s.refinedCells(level)) region.insert(c);
    std::vector<std::array<int, 2>> cells;
    for (int cv = 0; cv < d.cellsV; ++cv)
        for (int cu = 0; cu < d.cellsU; ++cu) {
            if (level > 0 && !region.count({cu / 2, cv / 2})) continue;
            const Vec3 c = s.evaluate((cu + 0.5) / d.cellsU, (cv + 0.5) / d.cellsV).position;
            if (distanceToBox(o.face, c) <= o.faceMargin) cells.push_back({cu, cv});
        }
    return cells;
}

struct Accumulator {
    double sum = 0.0, sum2 = 0.0, max = 0.0;
    int count = 0;
    void add(double d) {
        sum += d;
        sum2 += d * d;
        max = std::max(max, d);
        ++count;
    }
    FitDistances result() const {
        FitDistances s;
        s.samples = count;
        if (count > 0) {
            s.mean = sum / count;
            s.rms = std::sqrt(sum2 / count);
            s.max = max;
        }
        return s;
    }
};

// Area samples of the mesh: each triangle split k x k (k from its area and the spacing), one sample at
// the centroid of each small triangle.
std::vector<Vec3> areaSamples(const mesh::TriangleMesh& m, double spacing) {
    std::vector<Vec3> out;
    for (const Eigen::Vector3i& f : m.faces) {
        const Vec3 &p0 = m.positions[f[0]], &p1 = m.positions[f[1]], &p2 = m.positions[f[2]];
        const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
        const int k = std::max(1, static_cast<int>(std::ceil(std::sqrt(area / (0.5 * spacing * spacing)))));
        for (int i = 0; i < k; ++i)
            for (int j = 0; i + j < k; ++j) {
                // Upward small triangle (i,j),(i+1,j),(i,j+1) and, where it exists, the downward one.
                out.push_back(p0 + ((i + 1.0 / 3.0) * (p1 - p0) + (j + 1.0 / 3.0) * (p2 - p0)) / k);
                if (i + j + 1 < k) out.push_back(p0 + ((i + 2.0 / 3.0) * (p1 - p0) + (j + 2.0 / 3.0) * (p2 - p0)) / k);
            }
    }
    return out;
}

}  // namespace

HeadMeshFit fitHeadToMesh(const mesh::TriangleMesh& m, const HeadMeshFitOptions& o) {
    Stopwatch clock;
    const raycast::RayScene scene(m);
    // The lowest point of the surface (vertices no face uses, as a cropped mesh keeps, do not count).
    double yBottom = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3i& f : m.faces)
        for (int k = 0; k < 3; ++k) yBottom = std::min(yBottom, m.positions[f[k]].y());

    // Targets from the outermost hit of each ray.
    std::vector<Vec2> uv;
    std::vector<Vec3> target;
    std::vector<HeadMeshSample> samples;
    std::vector<raycast::Ray> rays;
    std::vector<Vec2> rayUV;
    for (int j = 0; j < o.samplesV; ++j)
        for (int i = 0; i < o.samplesU; ++i) {
            const double u = (i + 0.5) / o.samplesU, v = (j + 0.5) / o.samplesV;
            rays.push_back(sampleRay(o, yBottom, u, v));
            rayUV.emplace_back(u, v);
        }
    std::vector<std::vector<raycast::Hit>> hits(rays.size());
    tbb::parallel_for(std::size_t(0), rays.size(), [&](std::size_t k) { hits[k] = scene.intersectAll(rays[k]); });
    for (std::size_t k = 0; k < rays.size(); ++k)
        if (!hits[k].empty()) {
            uv.push_back(rayUV[k]);
            target.push_back(hits[k].back().point);
            samples.push_back({rayUV[k], hits[k].back().face, hits[k].back().barycentric});
        }

    spline::GenericHeadOptions g;
    g.cellsU = o.cellsU;
    g.cellsV = o.cellsV;
    spline::HierarchicalSurface s = spline::makeGenericHead(g);
    if (static_cast<int>(target.size()) < s.dofCount(0))
        throw Error("head fit: only " + std::to_string(target.size()) + " of " + std::to_string(rays.size()) +
                    " rays hit the mesh; is it a head in the template frame (mm, +Y up, +Z anterior)?");

    auto fitAll = [&] {
        for (int level = 0; level < s.levelCount(); ++level) fitLevel(s, level, uv, target, o);
    };
    auto phase = [&](const char* what) {
        logDebug("head fit: " + std::string(what) + " at " + std::to_string(clock.elapsedMs()) + " ms");
    };
    phase("rays cast");
    fitLevel(s, 0, uv, target, o);
    for (int level = 1; level <= o.uniformLevels; ++level) {
        s.refineAll(level - 1);
        fitLevel(s, level, uv, target, o);
    }
    for (int k = 0; k < o.faceLevels; ++k) {
        const int parent = s.levelCount() - 1;
        const auto cells = faceCells(s, parent, o);
        if (cells.empty()) break;
        s.refine(parent, cells);
        fitLevel(s, parent + 1, uv, target, o);
    }
    phase("levels fitted");
    for (int it = 0; it < o.reparameterisations; ++it) {
        const spline::ClosestParameterFinder finder(s);
        tbb::parallel_for(std::size_t(0), uv.size(),
                          [&](std::size_t k) { uv[k] = finder.polish(target[k], uv[k]).uv; });
        fitAll();
        phase("re-parameterised and refitted");
    }

    HeadMeshFit out;
    HeadFitReport& r = out.report;
    r.rays = static_cast<int>(rays.size());
    r.fitSamples = static_cast<int>(target.size());
    for (int level = 0; level < s.levelCount(); ++level) r.unknowns.push_back(s.dofCount(level));
    r.reparameterisations = o.reparameterisations;

    // Mesh -> surface on area samples.
    {
        const spline::ClosestParameterFinder finder(s);
        const std::vector<Vec3> samples = areaSamples(m, o.meshSampleSpacing);
        std::vector<double> dist(samples.size());
        tbb::parallel_for(std::size_t(0), samples.size(),
                          [&](std::size_t k) { dist[k] = finder.find(samples[k]).distance; });
        Accumulator all, face;
        for (std::size_t k = 0; k < samples.size(); ++k) {
            all.add(dist[k]);
            if (o.face.contains(samples[k])) face.add(dist[k]);
        }
        r.meshToSurface = all.result();
        r.meshToSurfaceFace = face.result();
        phase("mesh -> surface measured");
    }
    // Surface -> mesh on a tessellation, leaving out points over the mesh's boundary.
    {
        std::map<std::pair<int, int>, int> edgeUse;
        for (const Eigen::Vector3i& f : m.faces)
            for (int e = 0; e < 3; ++e) {
                const int a = f[e], b = f[(e + 1) % 3];
                ++edgeUse[{std::min(a, b), std::max(a, b)}];
            }
        std::set<std::pair<int, int>> boundary;
        std::set<int> boundaryVertices;
        for (const auto& [e, count] : edgeUse)
            if (count == 1) {
                boundary.insert(e);
                boundaryVertices.insert(e.first);
                boundaryVertices.insert(e.second);
            }
        const mesh::TriangleMesh t = spline::tessellate(s, {256, 256, false});
        const std::vector<raycast::ClosestPoint> cps = scene.closestPoints(t.positions);
        Accumulator all, face;
        const double eps = 1e-7;
        for (std::size_t k = 0; k < cps.size(); ++k) {
            const raycast::ClosestPoint& c = cps[k];
            const Eigen::Vector3i& f = m.faces[c.face];
            const double b1 = c.barycentric.x(), b2 = c.barycentric.y(), b0 = 1.0 - b1 - b2;
            const std::array<double, 3> b = {b0, b1, b2};
            bool overBoundary = false;
            for (int e = 0; e < 3; ++e) {
                const int opposite = (e + 2) % 3;  // edge (e, e+1) carries the point when b[opposite] ~ 0
                if (b[opposite] < eps) {
                    const int a = f[e], bb = f[(e + 1) % 3];
                    if (boundary.count({std::min(a, bb), std::max(a, bb)})) overBoundary = true;
                }
                if (b[e] > 1.0 - eps && boundaryVertices.count(f[e])) overBoundary = true;
            }
            if (overBoundary) continue;
            all.add(c.distance);
            if (o.face.contains(t.positions[k])) face.add(c.distance);
        }
        r.surfaceToMesh = all.result();
        r.surfaceToMeshFace = face.result();
    }
    r.timeMs = clock.elapsedMs();
    for (std::size_t k = 0; k < uv.size(); ++k) samples[k].uv = uv[k];
    out.samples = std::move(samples);
    out.surface = std::move(s);
    return out;
}

std::string formatHeadFitReport(const HeadFitReport& r) {
    std::string text;
    char line[256];
    std::snprintf(line, sizeof line, "%d rays, %d hits fitted; unknowns per level:", r.rays, r.fitSamples);
    text += line;
    for (int n : r.unknowns) text += " " + std::to_string(n);
    std::snprintf(line, sizeof line, "; %d re-parameterisations; %.0f ms\n", r.reparameterisations, r.timeMs);
    text += line;
    text += "distance, mm            samples      rms     mean      max\n";
    auto row = [&](const char* name, const FitDistances& d) {
        std::snprintf(line, sizeof line, "%-22s %8d %8.3f %8.3f %8.3f\n", name, d.samples, d.rms, d.mean, d.max);
        text += line;
    };
    row("mesh -> surface, head", r.meshToSurface);
    row("mesh -> surface, face", r.meshToSurfaceFace);
    row("surface -> mesh, head", r.surfaceToMesh);
    row("surface -> mesh, face", r.surfaceToMeshFace);
    return text;
}

}  // namespace likeness::methods

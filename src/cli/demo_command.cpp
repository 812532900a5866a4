// `likeness demo`: the generic head fitted to a built-in set of targets with tangent planes — the
// engine of the reconstruction on a case that needs no input files.
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "cli/commands.h"
#include "core/log.h"
#include "core/stopwatch.h"
#include "fitting/surface_fitter.h"
#include "mesh/mesh_writer.h"
#include "spline/generic_head.h"
#include "spline/surface_json.h"
#include "spline/tessellate.h"

namespace likeness::cli {
namespace {

struct DemoOptions {
    std::string out = "likeness-demo.ply";
    std::string surfaceOut;
    int samples = 128;
    std::string route = "scattered";
};

// Height of the built-in facial relief above the generic head, mm, as a function of (u,v):
// nose, brow ridge, cheekbones, chin and lips, on a head 3 mm fuller overall.
double relief(double u, double v) {
    auto bump = [&](double cu, double cv, double su, double sv, double amp) {
        const double du = (u - cu) / su, dv = (v - cv) / sv;
        return amp * std::exp(-0.5 * (du * du + dv * dv));
    };
    return 3.0 + bump(0.5, 0.62, 0.022, 0.045, 14.0) + bump(0.5, 0.74, 0.09, 0.02, 5.0) +
           bump(0.40, 0.63, 0.03, 0.03, 4.0) + bump(0.60, 0.63, 0.03, 0.03, 4.0) + bump(0.5, 0.41, 0.04, 0.03, 6.0) +
           bump(0.5, 0.49, 0.035, 0.02, 4.0);
}

// The relief applied along the head's normal: point and normal of the target shape at (u,v).
std::pair<Vec3, Vec3> targetShape(const spline::HierarchicalSurface& head, double u, double v) {
    return spline::displacedPoint(head, relief, u, v);
}

int runDemo(const DemoOptions& o) {
    Stopwatch total;
    spline::HierarchicalSurface head = spline::makeGenericHead();
    head.refineAll(0);
    std::vector<std::array<int, 2>> face;  // level-1 cells over the face
    const spline::SurfaceDomain& d1 = head.domain(1);
    for (int cv = 0; cv < d1.cellsV; ++cv)
        for (int cu = 0; cu < d1.cellsU; ++cu) {
            const double u = (cu + 0.5) / d1.cellsU, v = (cv + 0.5) / d1.cellsV;
            if (u > 0.3 && u < 0.7 && v > 0.3 && v < 0.9) face.push_back({cu, cv});
        }
    head.refine(1, face);

    // About 30 targets: midline, bilateral pairs across the face, and a few on the vault.
    const std::vector<std::array<double, 2>> uvs = {
        {0.5, 0.40}, {0.5, 0.46}, {0.5, 0.52}, {0.5, 0.58}, {0.5, 0.63}, {0.5, 0.69}, {0.5, 0.75}, {0.5, 0.82},
        {0.44, 0.42}, {0.56, 0.42}, {0.43, 0.50}, {0.57, 0.50}, {0.42, 0.58}, {0.58, 0.58}, {0.40, 0.64},
        {0.60, 0.64}, {0.44, 0.70}, {0.56, 0.70}, {0.40, 0.76}, {0.60, 0.76}, {0.35, 0.55}, {0.65, 0.55},
        {0.33, 0.68}, {0.67, 0.68}, {0.25, 0.70}, {0.75, 0.70}, {0.0, 0.75}, {0.5, 0.95}, {0.25, 0.90}, {0.75, 0.90}};
    std::vector<fitting::Constraint> constraints;
    for (const auto& [u, v] : uvs) {
        fitting::Constraint c;
        c.uv = Vec2(u, v);
        auto [p, n] = targetShape(head, u, v);
        c.target = p;
        c.normal = n;
        constraints.push_back(c);
    }
    fitting::FitPlan plan;
    plan.steps = {{0, 0.6}, {1, 0.8}, {2, 1.0}};
    fitting::FitOptions options;
    options.route = o.route == "least-norm" ? fitting::FitRoute::LeastNorm : fitting::FitRoute::Scattered;
    fitting::SurfaceFitter fitter(head, constraints, plan, options);
    const fitting::FitResult result = fitter.fit();

    std::printf("Likeness demo: generic head, %d levels (%dx%d cells at level 0), %zu targets with tangent planes\n",
                head.levelCount(), head.domain(0).cellsU, head.domain(0).cellsV, constraints.size());
    std::printf("plan %s, route %s, tolerance %.3f mm / %.2f deg\n\n", plan.describe().c_str(), o.route.c_str(),
                options.tolerance, options.normalToleranceDeg);
    std::fputs(fitting::formatFitReport(result).c_str(), stdout);
    if (logLevel() >= LogLevel::Debug)
        for (std::size_t k = 0; k < constraints.size(); ++k)
            std::printf("  target %2zu (u %.3f, v %.3f): %.4f mm, %.3f deg\n", k, constraints[k].uv.x(),
                        constraints[k].uv.y(), result.residuals[k].distance, result.residuals[k].normalAngleDeg);

    Stopwatch tess;
    const mesh::TriangleMesh m = spline::tessellate(fitter.surface(), {o.samples, o.samples, true});
    const double tessMs = tess.elapsedMs();
    mesh::writeMesh(o.out, m);
    if (!o.surfaceOut.empty()) spline::saveSurface(o.surfaceOut, fitter.surface());
    const auto box = m.bounds().size();
    std::printf("\ntessellated %dx%d: %zu vertices, %zu triangles, %.0f x %.0f x %.0f mm, %.3f ms\n", o.samples,
                o.samples, m.vertexCount(), m.faceCount(), box.x(), box.y(), box.z(), tessMs);
    std::printf("wrote %s%s%s (total %.1f ms)\n", o.out.c_str(), o.surfaceOut.empty() ? "" : " and ",
                o.surfaceOut.c_str(), total.elapsedMs());
    return result.converged ? 0 : 3;
}

}  // namespace

void addDemoCommand(CLI::App& app, Runner& run) {
    auto o = std::make_shared<DemoOptions>();
    CLI::App* cmd = app.add_subcommand("demo", "Fit the generic head to built-in targets and write it as PLY");
    cmd->add_option("-o,--out", o->out, "Output mesh (.ply or .obj)")->capture_default_str();
    cmd->add_option("--surface", o->surfaceOut, "Also save the fitted surface (likeness-hspline/1 JSON)");
    cmd->add_option("--samples", o->samples, "Tessellation samples around and up")->capture_default_str()->check(CLI::Range(8, 4096));
    cmd->add_option("--route", o->route, "Fitting route")->check(CLI::IsMember({"scattered", "least-norm"}))->capture_default_str();
    cmd->callback([o, &run] { run = [o] { return runDemo(*o); }; });
}

}  // namespace likeness::cli

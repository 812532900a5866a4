// likeness_bench_fitting: measured figures for the fitting engine, printed as markdown tables.
//
//   1. fit table: scattered constraints (positions only) on the generic head with 1..5 levels,
//      both routes (Scattered, LeastNorm), one-shot fits (SurfaceFitter construction + fit());
//   2. refit table: 121 dowels with tangent planes on 4 levels, first fit vs. refit after a new
//      tissue-depth set (SurfaceFitter::setTargets), plus 128x128 tessellation, against the
//      product target (refit + tessellation <= 2 ms on one core);
//   3. tessellation / bulk evaluation of a fitted 4-level head;
//   4. the 100 000-constraint target line.
//
// Usage: likeness_bench_fitting [--quick]   (--quick: counts up to 1000, levels up to 3)
//
// The fitter runs its per-constraint loops (association, distribution, residuals) with TBB once a pass has
// 4096 constraints or more, so the one-shot fits of 10 000 and more constraints use every core; the refit
// table pins TBB to one thread. Evaluation and tessellation are single-threaded.
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/stopwatch.h"
#include "fitting/surface_fitter.h"
#include "spline/generic_head.h"
#include "spline/tessellate.h"

namespace {

using likeness::Stopwatch;
using likeness::Vec2;
using likeness::Vec3;
namespace fitting = likeness::fitting;
namespace spline = likeness::spline;

constexpr unsigned kSeed = 20240601u;
constexpr double kPi = std::numbers::pi;

// Smooth relief of the target shape above the generic head, mm.
double relief(double u, double v) { return 6.0 * std::sin(6.0 * kPi * u) * std::sin(4.0 * kPi * v) + 3.0; }

// The generic head (16x12 cells) with `levels` levels, each refined everywhere.
spline::HierarchicalSurface makeHead(int levels) {
    spline::HierarchicalSurface head = spline::makeGenericHead();
    for (int l = 0; l + 1 < levels; ++l) head.refineAll(l);
    return head;
}

// Deterministic pseudo-random parameters: u in [0,1), v in [0.15, 0.9].
std::vector<Vec2> randomParameters(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> du(0.0, 1.0), dv(0.15, 0.9);
    std::vector<Vec2> uvs(static_cast<std::size_t>(n));
    for (Vec2& uv : uvs) {
        const double u = du(rng);
        uv = Vec2(u, dv(rng));
    }
    return uvs;
}

// Point and unit normal of the target shape (head + relief along the head's normal) at (u,v).
std::pair<Vec3, Vec3> targetShape(const spline::HierarchicalSurface& head, double u, double v) {
    return spline::displacedPoint(head, relief, u, v);
}

std::vector<fitting::Constraint> makeConstraints(const spline::HierarchicalSurface& head, const std::vector<Vec2>& uvs,
                                                 bool withNormals) {
    std::vector<fitting::Constraint> cs;
    cs.reserve(uvs.size());
    for (const Vec2& uv : uvs) {
        fitting::Constraint c;
        c.uv = uv;
        auto [p, n] = targetShape(head, uv.x(), uv.y());
        c.target = p;
        if (withNormals) c.normal = n;
        cs.push_back(c);
    }
    return cs;
}

double median(std::vector<double> xs) {
    if (xs.empty()) return 0.0;
    std::sort(xs.begin(), xs.end());
    const std::size_t n = xs.size();
    return n % 2 ? xs[n / 2] : 0.5 * (xs[n / 2 - 1] + xs[n / 2]);
}

// Median wall time of `runs` calls of f, ms.
template <class F>
double medianMs(int runs, F&& f) {
    std::vector<double> t;
    for (int r = 0; r < runs; ++r) {
        Stopwatch sw;
        f();
        t.push_back(sw.elapsedMs());
    }
    return median(t);
}

const char* routeName(fitting::FitRoute r) { return r == fitting::FitRoute::Scattered ? "Scattered" : "LeastNorm"; }

// Keeps results observable so the optimiser cannot drop the work being timed.
volatile double g_sink = 0.0;

// ===== 1. Fit table =====

struct FitRow {
    int constraints = 0;
    int levels = 0;
    fitting::FitRoute route = fitting::FitRoute::Scattered;
    std::string plan;
    bool skipped = false;
    double ms = 0.0;
    int runs = 0;
    fitting::FitResult result;
};

// One-shot fits (construction + fit(), as fitSurface does): median of several runs when a run is
// fast, a single run when it is slow.
FitRow runFit(const spline::HierarchicalSurface& head, const std::vector<fitting::Constraint>& cs, int levels,
              fitting::FitRoute route, int maxIterations = 200) {
    FitRow row;
    row.constraints = static_cast<int>(cs.size());
    row.levels = levels;
    row.route = route;
    const fitting::FitPlan plan = fitting::FitPlan::uniform(levels);
    row.plan = plan.describe();
    fitting::FitOptions options;
    options.route = route;
    options.tolerance = 0.01;
    options.maxIterations = maxIterations;
    auto once = [&](fitting::FitResult& out) {
        Stopwatch sw;
        fitting::SurfaceFitter fitter(head, cs, plan, options);
        out = fitter.fit();
        return sw.elapsedMs();
    };
    std::vector<double> times{once(row.result)};
    const int runs = times[0] < 50.0 ? 7 : times[0] < 500.0 ? 3 : 1;
    for (int r = 1; r < runs; ++r) {
        fitting::FitResult again;
        times.push_back(once(again));
    }
    row.ms = median(times);
    row.runs = runs;
    return row;
}

void printFitRow(const FitRow& r) {
    if (r.skipped) {
        std::printf("| %6d | %d | %-9s | skipped | | | | | |\n", r.constraints, r.levels, routeName(r.route));
        return;
    }
    std::printf("| %6d | %d | %-9s | %10.2f | %d | %4d | %10.4f | %10.5f | %-3s |\n", r.constraints, r.levels,
                routeName(r.route), r.ms, r.runs, r.result.iterations, r.result.maxResidual, r.result.meanResidual,
                r.result.converged ? "yes" : "no");
    std::fflush(stdout);
}

// ===== 2. Refit table =====

struct RefitRow {
    fitting::FitRoute route = fitting::FitRoute::Scattered;
    double firstMs = 0.0, refitMs = 0.0, tessMs = 0.0, comboMs = 0.0;
    fitting::FitResult first, refit;
};

struct RefitSummary {
    fitting::FitRoute route = fitting::FitRoute::Scattered;
    double comboMs = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--quick") == 0) {
            quick = true;
        } else if (std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0) {
            std::printf("usage: %s [--quick]\n  --quick  counts up to 1000 and levels up to 3 (smoke test)\n", argv[0]);
            return 0;
        } else {
            std::fprintf(stderr, "unknown argument '%s' (try --help)\n", argv[a]);
            return 2;
        }
    }
    Stopwatch total;

    std::printf("# likeness_bench_fitting%s\n\n", quick ? " --quick" : "");
    std::printf("- hardware threads: %u; compiler: %s;", std::thread::hardware_concurrency(), __VERSION__);
#if defined(__OPTIMIZE__) && defined(NDEBUG)
    std::printf(" optimised build, NDEBUG\n");
#else
    std::printf(" WARNING: unoptimised or assert-enabled build\n");
#endif
    std::printf("- surface: spline::makeGenericHead() (16x12 cells at level 0), refineAll on levels 0..L-2 for L levels\n");
    std::printf("- targets: head point at (u,v) + (6 sin(6 pi u) sin(4 pi v) + 3 mm) along the head normal; "
                "(u,v) from std::mt19937(seed %u), u in [0,1), v in [0.15,0.9]\n",
                kSeed);
    std::printf("- threads: the fitter's per-constraint loops run on TBB from 4096 constraints on (so 10 000 and "
                "more use every core, %d here); evaluation and tessellation are single-threaded\n\n",
                static_cast<int>(tbb::info::default_concurrency()));

    // ---------------------------------------------------------------- 1. fit table
    const std::vector<int> counts = quick ? std::vector<int>{32, 121, 1000} : std::vector<int>{32, 121, 1000, 10000, 100000};
    const int maxLevels = quick ? 3 : 5;
    const std::vector<fitting::FitRoute> routes = {fitting::FitRoute::Scattered, fitting::FitRoute::LeastNorm};

    std::vector<spline::HierarchicalSurface> heads;
    for (int l = 1; l <= maxLevels; ++l) heads.push_back(makeHead(l));

    std::printf("## 1. One-shot fits, positions only\n\n");
    std::printf("Plan: FitPlan::uniform(L) = steps (0,1.0) .. (L-1,1.0); FitOptions: tolerance 0.01 mm, maxIterations 200, "
                "minimumCoverage 0.5.\n");
    std::printf("Time = SurfaceFitter construction + fit() (what fitSurface costs), excluding building the head and the "
                "targets; median of `runs` runs.\n\n");
    std::printf("| constraints | levels | route | time ms | runs | iterations | max residual mm | mean residual mm | converged |\n");
    std::printf("|---:|---:|---|---:|---:|---:|---:|---:|---|\n");
    std::vector<FitRow> rows;
    for (int n : counts) {
        const std::vector<fitting::Constraint> cs = makeConstraints(heads[0], randomParameters(n, kSeed), false);
        for (int l = 1; l <= maxLevels; ++l)
            for (fitting::FitRoute route : routes) {
                rows.push_back(runFit(heads[l - 1], cs, l, route));
                printFitRow(rows.back());
            }
    }
    std::printf("\n(section 1: %.1f s)\n\n", total.elapsedMs() / 1000.0);

    // ---------------------------------------------------------------- 2. refit table
    std::optional<spline::HierarchicalSurface> fitted4;  // the 121-dowel scattered fit, for section 3
    std::vector<RefitSummary> refitSummary;              // for section 4
    {
        const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
        Stopwatch sectionClock;
        const spline::HierarchicalSurface head4 = makeHead(4);
        const std::vector<fitting::Constraint> dowels = makeConstraints(head4, randomParameters(121, kSeed + 1), true);
        std::vector<Vec3> deeper;  // a new tissue-depth set: every target 2 mm further out along its normal
        for (const fitting::Constraint& c : dowels) deeper.push_back(c.target + 2.0 * *c.normal);
        fitting::FitPlan plan;
        plan.steps = {{0, 0.6}, {1, 0.8}, {2, 0.9}, {3, 1.0}};
        const int firstRuns = 5, refitRuns = 21;

        std::vector<RefitRow> refits;
        for (fitting::FitRoute route : routes) {
            RefitRow rr;
            rr.route = route;
            fitting::FitOptions options;
            options.route = route;
            std::optional<fitting::SurfaceFitter> fitter;
            // First fit: a fresh SurfaceFitter, constructed and fitted (median over fresh fitters).
            std::vector<double> firstTimes;
            for (int r = 0; r < firstRuns; ++r) {
                fitter.reset();
                Stopwatch sw;
                fitter.emplace(head4, dowels, plan, options);
                rr.first = fitter->fit();
                firstTimes.push_back(sw.elapsedMs());
            }
            rr.firstMs = median(firstTimes);
            // Refit: new targets on the same fitter.
            rr.refitMs = medianMs(refitRuns, [&] {
                fitter->setTargets(deeper);
                rr.refit = fitter->fit();
            });
            rr.tessMs = medianMs(refitRuns, [&] {
                const likeness::mesh::TriangleMesh m = spline::tessellate(fitter->surface(), {128, 128, true});
                g_sink = g_sink + m.positions.back().x();
            });
            rr.comboMs = medianMs(refitRuns, [&] {
                fitter->setTargets(deeper);
                rr.refit = fitter->fit();
                const likeness::mesh::TriangleMesh m = spline::tessellate(fitter->surface(), {128, 128, true});
                g_sink = g_sink + m.positions.back().x();
            });
            if (route == fitting::FitRoute::Scattered) fitted4 = fitter->surface();
            refitSummary.push_back({route, rr.comboMs});
            refits.push_back(std::move(rr));
        }

        std::printf("## 2. Refit: 121 dowels with tangent planes, 4 levels (single thread)\n\n");
        std::printf("Head: 4 levels (refineAll on 0..2); plan %s; tolerance 0.01 mm / 0.5 deg, maxIterations 200.\n",
                    plan.describe().c_str());
        std::printf("First fit = SurfaceFitter construction + fit() (median of %d fresh fitters); refit = setTargets(targets "
                    "+ 2 mm along their normals) + fit() on the same fitter (median of %d); tessellation 128x128 with "
                    "normals (median of %d); refit+tess measured as one sequence (median of %d).\n",
                    firstRuns, refitRuns, refitRuns, refitRuns);
        std::printf("TBB limited to 1 thread (tbb::global_control): every figure of this table is single-threaded.\n\n");
        std::printf("| route | first fit ms | refit ms | tessellate 128 ms | refit+tess ms | refit/first | iterations "
                    "first/refit | max residual mm first/refit | max angle deg first/refit | converged first/refit | "
                    "target refit+tess <= 2 ms |\n");
        std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
        for (const RefitRow& rr : refits)
            std::printf("| %-9s | %8.3f | %8.3f | %8.3f | %8.3f | %5.2f | %d / %d | %.4f / %.4f | %.3f / %.3f | %s / %s | "
                        "%.3f ms vs 2 ms: %s |\n",
                        routeName(rr.route), rr.firstMs, rr.refitMs, rr.tessMs, rr.comboMs, rr.refitMs / rr.firstMs,
                        rr.first.iterations, rr.refit.iterations, rr.first.maxResidual, rr.refit.maxResidual,
                        rr.first.maxNormalAngleDeg, rr.refit.maxNormalAngleDeg, rr.first.converged ? "yes" : "no",
                        rr.refit.converged ? "yes" : "no", rr.comboMs, rr.comboMs <= 2.0 ? "PASS" : "MISS");
        std::printf("\nPer-step figures of the refits (last run):\n\n");
        for (const RefitRow& rr : refits) {
            std::printf("%s:\n```\n%s```\n", routeName(rr.route), fitting::formatFitReport(rr.refit).c_str());
        }
        std::printf("\n(section 2: %.1f s)\n\n", sectionClock.elapsedMs() / 1000.0);
    }

    // ---------------------------------------------------------------- 3. tessellation / evaluation
    {
        Stopwatch sectionClock;
        const spline::HierarchicalSurface& s = *fitted4;
        int nonzero = 0, active = 0;
        for (int level = 1; level < s.levelCount(); ++level)
            for (const auto& ij : s.activeControlPoints(level)) {
                ++active;
                if (s.offset(level, ij[0], ij[1]).norm() > 0.0) ++nonzero;
            }
        const spline::SurfaceDomain& fd = s.flattened().domain();
        std::printf("## 3. Tessellation and evaluation of a fitted 4-level head\n\n");
        std::printf("Surface: the 121-dowel scattered refit of section 2 (finest level %dx%d cells; %d of %d active "
                    "control points on levels 1..3 have nonzero offsets).\n\n",
                    fd.cellsU, fd.cellsV, nonzero, active);
        std::printf("| operation | size | median ms | per item |\n|---|---:|---:|---:|\n");
        for (int n : {128, 512}) {
            std::size_t verts = 0;
            const double ms = medianMs(n == 128 ? 21 : 9, [&] {
                const likeness::mesh::TriangleMesh m = spline::tessellate(s, {n, n, true});
                verts = m.vertexCount();
                g_sink = g_sink + m.positions.back().x();
            });
            std::printf("| tessellate %dx%d (normals) | %zu vertices | %.3f | %.1f ns/vertex |\n", n, n, verts, ms,
                        ms * 1e6 / static_cast<double>(verts));
        }
        const int points = 100000;
        const std::vector<Vec2> uvs = randomParameters(points, kSeed + 2);
        const double evalMs = medianMs(7, [&] {
            double acc = 0.0;
            for (const Vec2& uv : uvs) acc += s.evaluate(uv.x(), uv.y()).position.x();
            g_sink = g_sink + acc;
        });
        std::printf("| surface.evaluate (position, partials, normal) | %d random (u,v) | %.3f | %.1f ns/point |\n", points,
                    evalMs, evalMs * 1e6 / points);
        const double posMs = medianMs(7, [&] {
            double acc = 0.0;
            for (const Vec2& uv : uvs) acc += s.flattened().evaluatePosition(uv.x(), uv.y()).x();
            g_sink = g_sink + acc;
        });
        std::printf("| flattened().evaluatePosition (position only) | %d random (u,v) | %.3f | %.1f ns/point |\n", points,
                    posMs, posMs * 1e6 / points);
        std::printf("\n(section 3: %.1f s)\n\n", sectionClock.elapsedMs() / 1000.0);
    }

    // ---------------------------------------------------------------- 4. target line
    std::printf("## 4. Targets\n\n");
    const FitRow* best = nullptr;
    for (const FitRow& r : rows)
        if (r.constraints == 100000 && r.route == fitting::FitRoute::Scattered && !r.skipped && r.result.converged &&
            (!best || r.ms < best->ms))
            best = &r;
    const bool anyConverged = best != nullptr;
    if (!best)
        for (const FitRow& r : rows)
            if (r.constraints == 100000 && r.route == fitting::FitRoute::Scattered && !r.skipped && (!best || r.ms < best->ms))
                best = &r;
    if (best)
        std::printf("100 000 scattered constraints <= 100 ms: best %.1f ms (%d levels, plan %s, %d iterations, max residual "
                    "%.4f mm, %s) -> %s\n",
                    best->ms, best->levels, best->plan.c_str(), best->result.iterations, best->result.maxResidual,
                    best->result.converged ? "converged" : "NOT converged", best->ms <= 100.0 && anyConverged ? "PASS" : "MISS");
    else
        std::printf("100 000 scattered constraints <= 100 ms: not measured (--quick)\n");
    const FitRow* bestLeastNorm = nullptr;  // for comparison only; the target is about the scattered route
    for (const FitRow& r : rows)
        if (r.constraints == 100000 && r.route == fitting::FitRoute::LeastNorm && !r.skipped && r.result.converged &&
            (!bestLeastNorm || r.ms < bestLeastNorm->ms))
            bestLeastNorm = &r;
    if (bestLeastNorm)
        std::printf("  (for comparison, LeastNorm route at 100 000: best converged %.1f ms with %d levels)\n",
                    bestLeastNorm->ms, bestLeastNorm->levels);
    if (!quick) {
        // Multilevel B-spline approximation as in Lee, Wolberg and Shin's MBA (which seed 002 cites):
        // one pass per level, no iteration at the last level.
        const std::vector<fitting::Constraint> cs = makeConstraints(heads[0], randomParameters(100000, kSeed), false);
        const FitRow r = runFit(heads[4], cs, 5, fitting::FitRoute::Scattered, 1);
        std::printf("100 000 scattered constraints, one pass per level (MBA, 5 levels): %.1f ms, max residual %.4f mm, "
                    "mean %.5f mm -> %s (time)\n",
                    r.ms, r.result.maxResidual, r.result.meanResidual, r.ms <= 100.0 ? "PASS" : "MISS");
    }
    for (const RefitSummary& rs : refitSummary)
        std::printf("121-dowel refit (4 levels) + 128x128 tessellation <= 2 ms on one core, %s route: %.3f ms -> %s\n",
                    routeName(rs.route), rs.comboMs, rs.comboMs <= 2.0 ? "PASS" : "MISS");
    std::printf("\n(total %.1f s; sink %g)\n", total.elapsedMs() / 1000.0, static_cast<double>(g_sink));
    return 0;
}

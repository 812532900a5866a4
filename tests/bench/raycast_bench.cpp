// likeness_bench_raycast: measured throughput of raycast::RayScene, printed as markdown tables.
//
//   1. BVH build time of a ~1.3 M-triangle noisy icosphere (level 8), on one thread and on all cores;
//   2. nearest hits, all hits and closest points per second: a loop of single queries on one thread
//      (tbb::global_control max_allowed_parallelism 1, which also pins Embree's TBB-based builder), and
//      the batched calls on all cores.
//
// Usage: likeness_bench_raycast [--quick]   (--quick: level 7 (~330 k triangles) and a tenth of the queries)
#include <tbb/global_control.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <span>
#include <thread>
#include <vector>

#include "../raycast/raycast_fixtures.h"
#include "core/stopwatch.h"
#include "raycast/ray_scene.h"

namespace {

using likeness::Stopwatch;
using likeness::Vec3;
namespace raycast = likeness::raycast;
namespace mesh = likeness::mesh;

constexpr unsigned kSeed = 20261214u;
constexpr double kRadius = 100.0;  // mm, about a head

// An icosphere of `level` with smooth relief (±5 mm) and 0.05 mm random radial noise.
mesh::TriangleMesh noisySphere(int level) {
    mesh::TriangleMesh m = likeness::testing::icosphere(level, 1.0);
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> noise(-0.05, 0.05);
    for (Vec3& p : m.positions) {
        const double relief = 5.0 * std::sin(5.0 * p.x()) * std::sin(4.0 * p.y()) * std::cos(3.0 * p.z());
        p *= kRadius + relief + noise(rng);
    }
    return m;
}

// Rays from a sphere of radius 3 kRadius aimed at random points of the ball of radius kRadius (~all hit).
std::vector<raycast::Ray> makeRays(std::size_t n) {
    std::mt19937 rng(kSeed + 1);
    std::uniform_real_distribution<double> s(-1.0, 1.0);
    std::vector<raycast::Ray> rays(n);
    for (raycast::Ray& r : rays) {
        r.origin = 3.0 * kRadius * likeness::testing::randomDirection(rng);
        Vec3 target;
        do target = Vec3(s(rng), s(rng), s(rng));
        while (target.squaredNorm() > 1.0);
        r.direction = (kRadius * target - r.origin).normalized();
    }
    return rays;
}

// Points within ~15 mm of the surface (the use case: landmarks and tissue-depth markers near the skin).
std::vector<Vec3> makeNearPoints(std::size_t n) {
    std::mt19937 rng(kSeed + 2);
    std::uniform_real_distribution<double> offset(-10.0, 10.0);
    std::vector<Vec3> points(n);
    for (Vec3& p : points) p = (kRadius + offset(rng)) * likeness::testing::randomDirection(rng);
    return points;
}

// Points uniform in the cube of half-size 1.5 kRadius: many deep inside, where the search sphere of a
// point near the centre overlaps most of the mesh, so each query visits many faces.
std::vector<Vec3> makeBoxPoints(std::size_t n) {
    std::mt19937 rng(kSeed + 3);
    std::uniform_real_distribution<double> s(-1.5 * kRadius, 1.5 * kRadius);
    std::vector<Vec3> points(n);
    for (Vec3& p : points) p = Vec3(s(rng), s(rng), s(rng));
    return points;
}

// CPU time of the calling thread, ms: with other processes on the cores, wall time of a one-thread loop
// includes time the thread was not running; its CPU time does not.
double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Row {
    const char* query;
    std::size_t count;
    double singleMs;
    double singleCpuMs;
    double batchMs;
    double check;  // a sum of results, printed so the work cannot be optimised away
};

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const int level = quick ? 7 : 8;
    const std::size_t scale = quick ? 10 : 1;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());

    Stopwatch watch;
    const mesh::TriangleMesh m = noisySphere(level);
    const double generateMs = watch.elapsedMs();

    // ==== build ====
    constexpr int kBuilds = 3;
    double buildSingleMs = 1e300, buildSingleCpuMs = 1e300, buildAllMs = 1e300;
    for (int i = 0; i < kBuilds; ++i) {
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            const double cpu0 = threadCpuMs();
            watch.restart();
            const raycast::RayScene scene(m);
            buildSingleMs = std::min(buildSingleMs, watch.elapsedMs());
            buildSingleCpuMs = std::min(buildSingleCpuMs, threadCpuMs() - cpu0);
        }
        watch.restart();
        const raycast::RayScene scene(m);
        buildAllMs = std::min(buildAllMs, watch.elapsedMs());
    }
    const raycast::RayScene scene(m);

    const std::vector<raycast::Ray> rays = makeRays(1'000'000 / scale);
    const std::vector<raycast::Ray> allRays(rays.begin(), rays.begin() + static_cast<std::ptrdiff_t>(200'000 / scale));
    std::vector<Row> rows;

    {  // nearest hit
        Row r{"nearest hit (`intersect`)", rays.size(), 0, 0, 0, 0};
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            const double cpu0 = threadCpuMs();
            watch.restart();
            for (const raycast::Ray& ray : rays) r.check += scene.intersect(ray).hit ? 1.0 : 0.0;
            r.singleMs = watch.elapsedMs();
            r.singleCpuMs = threadCpuMs() - cpu0;
        }
        watch.restart();
        const std::vector<raycast::Hit> hits = scene.intersect(rays);
        r.batchMs = watch.elapsedMs();
        for (const raycast::Hit& h : hits) r.check -= h.hit ? 1.0 : 0.0;  // 0 when batch == single
        r.check += static_cast<double>(std::count_if(hits.begin(), hits.end(), [](const auto& h) { return h.hit; }));
        rows.push_back(r);
    }
    {  // all hits: RayScene has no batched call for it, so only the single-thread loop is measured
        Row r{"all hits (`intersectAll`)", allRays.size(), 0, 0, 0, 0};
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            const double cpu0 = threadCpuMs();
            watch.restart();
            for (const raycast::Ray& ray : allRays) r.check += static_cast<double>(scene.intersectAll(ray).size());
            r.singleMs = watch.elapsedMs();
            r.singleCpuMs = threadCpuMs() - cpu0;
        }
        rows.push_back(r);
    }
    // closest points, near the surface and uniform in the box
    const auto closestRow = [&](const char* name, const std::vector<Vec3>& points) {
        Row r{name, points.size(), 0, 0, 0, 0};
        double single = 0.0;
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            const double cpu0 = threadCpuMs();
            watch.restart();
            for (const Vec3& p : points) single += scene.closestPoint(p).distance;
            r.singleMs = watch.elapsedMs();
            r.singleCpuMs = threadCpuMs() - cpu0;
        }
        watch.restart();
        const std::vector<raycast::ClosestPoint> closest = scene.closestPoints(points);
        r.batchMs = watch.elapsedMs();
        double batch = 0.0;
        for (const raycast::ClosestPoint& c : closest) batch += c.distance;
        r.check = single == batch ? batch / static_cast<double>(points.size()) : -1.0;
        rows.push_back(r);
    };
    closestRow("closest point, within 15 mm of the surface", makeNearPoints(400'000 / scale));
    closestRow("closest point, uniform in the bounding box x1.5", makeBoxPoints(20'000 / scale));

    double load = -1.0;
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
        std::fclose(f);
    }
    std::printf("## raycast::RayScene (%s, %u hardware threads, 1-min load average %.2f at the end)\n\n",
                quick ? "--quick" : "full", cores, load);
    std::printf(
        "Mesh: noisy icosphere level %d, radius %.0f mm: %zu triangles, %zu vertices (generated in %.0f ms).\n\n",
        level, kRadius, m.faceCount(), m.vertexCount(), generateMs);
    std::printf("| BVH build (best of %d) | 1 thread | 1 thread, CPU time | %u threads |\n|---|---:|---:|---:|\n",
                kBuilds, cores);
    std::printf("| RayScene(mesh), ms | %.0f | %.0f | %.0f |\n\n", buildSingleMs, buildSingleCpuMs, buildAllMs);
    std::printf(
        "| query | count | 1 thread, loop of singles (/s) | same, per CPU-second of that thread (/s) | "
        "batched, %u threads (/s) | batched / single | check |\n",
        cores);
    std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows) {
        const auto n = static_cast<double>(r.count);
        const double single = n / (r.singleMs * 1e-3);
        const double cpu = n / (r.singleCpuMs * 1e-3);
        if (r.batchMs > 0.0) {
            const double batch = n / (r.batchMs * 1e-3);
            std::printf("| %s | %zu | %.3g | %.3g | %.3g | %.2f | %.6g |\n", r.query, r.count, single, cpu, batch,
                        batch / single, r.check);
        } else {
            std::printf("| %s | %zu | %.3g | %.3g | n/a | n/a | %.6g |\n", r.query, r.count, single, cpu, r.check);
        }
    }
    std::printf("\ncheck: hits counted, crossings counted, mean closest distance in mm (-1 if batch != single).\n");
    return 0;
}

// likeness_bench_growth: the growth model's validation and speed, printed as markdown tables.
//
//   1. Validation on ../shared/data/growth-heads (expected heads at ages 6 and 12, same vertex order, so the
//      true age-12 position of every vertex is known): the age-6 head, scaled to mm, is grown to 12 with K
//      landmarks spread by farthest-point sampling, their age-12 positions taken from the age-12 head, and
//      automatic weights; per-vertex error against the age-12 head next to "no growth" and "uniform scaling
//      by the landmark centroid size". A tuning table for K = 20 on the boy (falloff, radius, normalisation,
//      expansion share) picks the automatic weights for the curve K = 5, 10, 20, 40, boy and girl.
//   2. Speed: growing a ~1 M-vertex mesh with 20 landmarks (target <= 20 ms), and a brush stroke on a
//      ~500 k-vertex mesh with the re-grow of the vertices it touched (target <= 5 ms).
//
// Usage: likeness_bench_growth [--data DIR] [--quick] [--speed]   (DIR defaults to ../shared/data; --quick:
// fewer tuning rows and smaller speed meshes; --speed: the speed tables only)
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/stopwatch.h"
#include "growth/automatic_weights.h"
#include "growth/growth_model.h"
#include "growth/weight_brush.h"
#include "mesh/mesh_reader.h"
#include "mesh/vertex_normals.h"

namespace {

using likeness::Stopwatch;
using likeness::Vec3;
using likeness::Vec3i;
namespace growth = likeness::growth;
namespace mesh = likeness::mesh;

constexpr int kNoseTip = 13838;  // growth-heads README: the nose tip at every age (0-based)

struct Head {
    std::string name;
    mesh::TriangleMesh at6, at12;
};

// The heads' README gives the scale to mm per file; faces are flipped for outward normals.
Head loadHead(const std::string& dir, const std::string& who, double k6, double k12) {
    Head h;
    h.name = who == "Boy" ? "boy" : "girl";
    mesh::ReadOptions o;
    o.scale = k6;
    h.at6 = mesh::readMesh(dir + "/Expected" + who + "_6_00.obj", o);
    o.scale = k12;
    h.at12 = mesh::readMesh(dir + "/Expected" + who + "_12_00.obj", o);
    for (mesh::TriangleMesh* m : {&h.at6, &h.at12})
        for (Vec3i& f : m->faces) std::swap(f[1], f[2]);
    return h;
}

// K vertices spread by farthest-point sampling (Euclidean), from `start`. Also the covering radius: the
// largest distance of any vertex to its nearest sample.
std::vector<int> farthestPoints(const mesh::TriangleMesh& m, int k, int start, double* covering) {
    std::vector<double> d(m.vertexCount(), 1e300);
    std::vector<int> picked = {start};
    while (true) {
        const Vec3 p = m.positions[static_cast<std::size_t>(picked.back())];
        for (std::size_t v = 0; v < m.vertexCount(); ++v) d[v] = std::min(d[v], (m.positions[v] - p).norm());
        const auto far = std::max_element(d.begin(), d.end());
        if (static_cast<int>(picked.size()) == k) {
            if (covering) *covering = *far;
            return picked;
        }
        picked.push_back(static_cast<int>(far - d.begin()));
    }
}

struct Errors {
    double mean = 0, p95 = 0, max = 0;
    double landmarkMax = 0;  // the landmarks against their age-12 positions
};

Errors errors(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    std::vector<double> e(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) e[i] = (a[i] - b[i]).norm();
    Errors r;
    for (double x : e) r.mean += x;
    r.mean /= static_cast<double>(e.size());
    std::sort(e.begin(), e.end());
    r.p95 = e[static_cast<std::size_t>(0.95 * static_cast<double>(e.size() - 1))];
    r.max = e.back();
    return r;
}

std::vector<growth::GrowthLandmark> landmarks(const Head& h, const std::vector<int>& vertices) {
    std::vector<growth::GrowthLandmark> ls;
    for (int v : vertices)
        ls.push_back({"v" + std::to_string(v),
                      v,
                      {{6.0, h.at6.positions[static_cast<std::size_t>(v)]},
                       {12.0, h.at12.positions[static_cast<std::size_t>(v)]}},
                      std::nullopt});
    return ls;
}

struct Config {
    growth::Falloff falloff = growth::Falloff::Wendland;
    double radiusFactor = 2.0;  // radius = factor x covering radius of the landmarks
    growth::Normalisation normalisation = growth::Normalisation::Everywhere;
    double expansionShare = 0.0;
    bool linearPrecision = false;
    double ridge = 1e-3;
};

std::string methodName(const Config& c) {
    if (c.linearPrecision) {
        char b[64];
        std::snprintf(b, sizeof b, "moving least squares (ridge %.0e)", c.ridge);
        return b;
    }
    return c.normalisation == growth::Normalisation::Everywhere         ? "normalised everywhere"
           : c.normalisation == growth::Normalisation::WhereOverlapping ? "normalised where overlapping"
                                                                        : "not normalised";
}

Errors growError(const Head& h, int k, const Config& c, double* radiusOut = nullptr, double* ms = nullptr) {
    double covering = 0;
    const std::vector<int> picked = farthestPoints(h.at6, k, kNoseTip, &covering);
    const auto ls = landmarks(h, picked);
    growth::AutoWeightOptions o;
    o.radiusMm = c.radiusFactor * covering;
    o.falloff = c.falloff;
    o.normalisation = c.normalisation;
    o.expansionShare = c.expansionShare;
    o.linearPrecision = c.linearPrecision;
    o.ridge = c.ridge;
    Stopwatch watch;
    const growth::GrowthWeights w = growth::automaticWeights(h.at6, ls, o);
    const growth::GrowResult r = growth::growMesh(h.at6, ls, w, {6.0, 12.0, growth::Interpolation::Linear});
    if (ms) *ms = watch.elapsedMs();
    if (radiusOut) *radiusOut = o.radiusMm;
    Errors e = errors(r.mesh.positions, h.at12.positions);
    for (int v : picked)
        e.landmarkMax = std::max(
            e.landmarkMax,
            (r.mesh.positions[static_cast<std::size_t>(v)] - h.at12.positions[static_cast<std::size_t>(v)]).norm());
    return e;
}

Errors uniformScaling(const Head& h, int k) {
    const std::vector<int> picked = farthestPoints(h.at6, k, kNoseTip, nullptr);
    Vec3 c6 = Vec3::Zero(), c12 = Vec3::Zero();
    for (int v : picked) {
        c6 += h.at6.positions[static_cast<std::size_t>(v)];
        c12 += h.at12.positions[static_cast<std::size_t>(v)];
    }
    c6 /= static_cast<double>(k);
    c12 /= static_cast<double>(k);
    double s6 = 0, s12 = 0;
    for (int v : picked) {
        s6 += (h.at6.positions[static_cast<std::size_t>(v)] - c6).squaredNorm();
        s12 += (h.at12.positions[static_cast<std::size_t>(v)] - c12).squaredNorm();
    }
    const double s = std::sqrt(s12 / s6);
    std::vector<Vec3> p(h.at6.vertexCount());
    for (std::size_t v = 0; v < p.size(); ++v) p[v] = c12 + s * (h.at6.positions[v] - c6);
    return errors(p, h.at12.positions);
}

// A latitude-longitude sphere of radius 100 mm with about n vertices, outward.
mesh::TriangleMesh latLongSphere(std::size_t n) {
    const int rings = static_cast<int>(std::sqrt(static_cast<double>(n) / 2.0));
    const int around = 2 * rings;
    mesh::TriangleMesh m;
    m.positions.emplace_back(0, 0, 100);
    for (int i = 1; i < rings; ++i) {
        const double theta = M_PI * i / rings;
        for (int j = 0; j < around; ++j) {
            const double phi = 2.0 * M_PI * j / around;
            m.positions.emplace_back(100.0 * std::sin(theta) * std::cos(phi), 100.0 * std::sin(theta) * std::sin(phi),
                                     100.0 * std::cos(theta));
        }
    }
    m.positions.emplace_back(0, 0, -100);
    const int south = static_cast<int>(m.positions.size()) - 1;
    const auto at = [&](int i, int j) { return 1 + (i - 1) * around + (j % around); };
    for (int j = 0; j < around; ++j) m.faces.emplace_back(0, at(1, j), at(1, j + 1));
    for (int i = 1; i + 1 < rings; ++i)
        for (int j = 0; j < around; ++j) {
            m.faces.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            m.faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    for (int j = 0; j < around; ++j) m.faces.emplace_back(south, at(rings - 1, j + 1), at(rings - 1, j));
    return m;
}

// CPU time of the calling thread, ms: on a shared machine a one-thread loop's wall time includes the time
// the thread was not running.
double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

std::string loadAverage() {
    std::ifstream f("/proc/loadavg");
    std::string one, five;
    f >> one >> five;
    return one + " (1 min), " + five + " (5 min)";
}

void printErrorRow(const char* head, const std::string& k, const char* method, const Errors& e) {
    std::printf("| %s | %s | %s | %.2f | %.2f | %.2f |\n", head, k.c_str(), method, e.mean, e.p95, e.max);
}

}  // namespace

int main(int argc, char** argv) {
    std::string data = std::string(LIKENESS_BENCH_SOURCE_DIR) + "/../shared/data";
    bool quick = false, speedOnly = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--data") && i + 1 < argc)
            data = argv[++i];
        else if (!std::strcmp(argv[i], "--quick"))
            quick = true;
        else if (!std::strcmp(argv[i], "--speed"))
            speedOnly = true;
    }
    const std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M", std::localtime(&now));
    std::printf("likeness_bench_growth, %s, load %s\n\n", date, loadAverage().c_str());

    const std::string heads = data + "/growth-heads";
    if (speedOnly) {
    } else if (std::filesystem::is_directory(heads)) {
        const std::vector<Head> hs = {loadHead(heads, "Boy", 15259.0, 16293.2),
                                      loadHead(heads, "Girl", 14988.1, 15963.3)};

        // ==== tuning at K = 20 on the boy ====
        std::printf("### Tuning the automatic weights: boy, K = 20 (radius = factor x covering radius)\n\n");
        std::printf(
            "| weights | falloff | radius factor | radius (mm) | expansion share | mean (mm) | p95 (mm) | max (mm) | "
            "landmarks max (mm) |\n");
        std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
        std::vector<Config> grid;
        using F = growth::Falloff;
        const std::vector<F> falloffs =
            quick ? std::vector<F>{F::Wendland}
                  : std::vector<F>{F::Wendland, F::Smooth, F::Linear, F::Gaussian, F::Inverse};
        const std::vector<double> factors = quick ? std::vector<double>{2.0} : std::vector<double>{1.0, 1.5, 2.0, 3.0};
        for (F f : falloffs)
            for (double factor : factors)
                grid.push_back({f, factor, growth::Normalisation::Everywhere, 0.0, false, 0.0});
        for (double share : {0.5, 1.0})
            grid.push_back({F::Wendland, 2.0, growth::Normalisation::Everywhere, share, false, 0.0});
        grid.push_back({F::Wendland, 2.0, growth::Normalisation::WhereOverlapping, 0.0, false, 0.0});
        for (F f : falloffs)
            for (double factor : quick ? std::vector<double>{2.0} : std::vector<double>{1.5, 2.0, 3.0, 4.0})
                grid.push_back({f, factor, growth::Normalisation::Everywhere, 0.0, true, 1e-3});
        for (double ridge : {1e-2, 1e-4, 1e-6})
            grid.push_back({F::Inverse, 3.0, growth::Normalisation::Everywhere, 0.0, true, ridge});
        for (double ridge : {1e-2, 1e-4, 1e-6})
            grid.push_back({F::Wendland, 2.0, growth::Normalisation::Everywhere, 0.0, true, ridge});
        Config best = grid.front(), bestShepard = grid.front();
        double bestMean = 1e300, bestShepardMean = 1e300;
        for (const Config& c : grid) {
            double radius = 0;
            const Errors e = growError(hs[0], 20, c, &radius);
            std::printf("| %s | %s | %.1f | %.1f | %.1f | %.3f | %.3f | %.3f | %.3f |\n", methodName(c).c_str(),
                        growth::falloffName(c.falloff).c_str(), c.radiusFactor, radius, c.expansionShare, e.mean, e.p95,
                        e.max, e.landmarkMax);
            // The curve uses weights that take every landmark to its target (as an artist expects).
            if (e.landmarkMax < 0.01 && e.mean < bestMean) {
                bestMean = e.mean;
                best = c;
            }
            if (!c.linearPrecision && e.landmarkMax < 0.01 && e.mean < bestShepardMean) {
                bestShepardMean = e.mean;
                bestShepard = c;
            }
        }
        for (const Config* c : {&bestShepard, &best})
            std::printf("\nbest interpolating%s: %s, %s falloff, radius %.1f x covering, expansion share %.1f",
                        c == &best ? "" : " normalised falloff", methodName(*c).c_str(),
                        growth::falloffName(c->falloff).c_str(), c->radiusFactor, c->expansionShare);
        std::printf("\n\n");

        // ==== the curve ====
        std::printf("### Validation: age 6 grown to 12, per-vertex error against the age-12 head\n\n");
        std::printf("| head | K | method | mean (mm) | p95 (mm) | max (mm) |\n|---|---:|---|---:|---:|---:|\n");
        for (const Head& h : hs) {
            printErrorRow(h.name.c_str(), "-", "no growth", errors(h.at6.positions, h.at12.positions));
            for (int k : {5, 10, 20, 40}) {
                double ms = 0;
                const Errors e = growError(h, k, best, nullptr, &ms);
                printErrorRow(h.name.c_str(), std::to_string(k), "uniform scaling (landmark centroid size)",
                              uniformScaling(h, k));
                double shepardMs = 0;
                const Errors es = growError(h, k, bestShepard, nullptr, &shepardMs);
                char label[128];
                std::snprintf(label, sizeof label, "growth model, normalised falloff (weights + grow %.0f ms)",
                              shepardMs);
                printErrorRow(h.name.c_str(), std::to_string(k), label, es);
                std::snprintf(label, sizeof label, "growth model, %s (weights + grow %.0f ms)",
                              methodName(best).c_str(), ms);
                printErrorRow(h.name.c_str(), std::to_string(k), label, e);
            }
        }
        std::printf("\n");
    } else {
        std::printf("(validation skipped: %s not found)\n\n", heads.c_str());
    }

    // ==== speed ====
    std::printf("### Speed\n\n| what | mesh | time (ms) | target |\n|---|---|---:|---|\n");
    {
        const mesh::TriangleMesh m = latLongSphere(quick ? 100'000 : 1'000'000);
        double covering = 0;
        const std::vector<int> picked = farthestPoints(m, 20, 0, &covering);
        std::vector<growth::GrowthLandmark> ls;
        for (int v : picked) {
            const Vec3 p = m.positions[static_cast<std::size_t>(v)];
            ls.push_back({"v" + std::to_string(v), v, {{6.0, p}, {12.0, 1.08 * p + Vec3(0, 1, 2)}}, std::nullopt});
        }
        // The weights the validation recommends: moving least squares with the inverse falloff, radius 3 x
        // covering, shift only.
        growth::AutoWeightOptions o;
        o.radiusMm = 3.0 * covering;
        o.linearPrecision = true;
        o.falloff = growth::Falloff::Inverse;
        Stopwatch watch;
        const growth::GrowthWeights w = growth::automaticWeights(m, ls, o);
        const double weightsMs = watch.elapsedMs();
        mesh::TriangleMesh withNormals = m;
        mesh::computeAngleWeightedNormals(withNormals);
        watch.restart();
        const growth::Grower grower(m.positions, withNormals.normals, w);
        const double compileMs = watch.elapsedMs();
        std::vector<growth::LandmarkGrowth> g;
        for (const growth::GrowthLandmark& l : ls)
            g.push_back(growth::landmarkGrowth(growth::growthVector(l, 6.0, 12.0, growth::Interpolation::Linear),
                                               withNormals.normals[static_cast<std::size_t>(l.vertex)]));
        std::vector<Vec3> out;
        grower.grow(g, out);  // first touch of the output buffer
        std::vector<double> times;
        for (int i = 0; i < 21; ++i) {
            watch.restart();
            grower.grow(g, out);
            times.push_back(watch.elapsedMs());
        }
        std::vector<double> single, singleCpu;
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            for (int i = 0; i < 7; ++i) {
                const double cpu0 = threadCpuMs();
                watch.restart();
                grower.grow(g, out);
                single.push_back(watch.elapsedMs());
                singleCpu.push_back(threadCpuMs() - cpu0);
            }
        }
        watch.restart();
        const growth::GrowResult once = growth::growMesh(m, ls, w, {6.0, 12.0, growth::Interpolation::Linear});
        const double oneShotMs = watch.elapsedMs();
        char what[160];
        std::snprintf(what, sizeof what, "%zu vertices, %zu triangles, %zu weight pairs", m.vertexCount(),
                      m.faceCount(), grower.entryCount());
        std::printf("| grow, 20 landmarks (`Grower::grow`, median of 21; fastest %.2f) | %s | %.2f | <= 20 %s |\n",
                    *std::min_element(times.begin(), times.end()), what, median(times),
                    median(times) <= 20.0 ? "met" : "MISSED");
        std::printf("| the same on 1 thread (median of 7; CPU time %.2f) | same | %.2f | |\n", median(singleCpu),
                    median(single));
        std::printf("| compile the weights (`Grower`) | same | %.1f | |\n", compileMs);
        std::printf("| one shot (`growMesh`: normals, compile, grow, copy) | same | %.1f | |\n", oneShotMs);
        std::printf("| automatic weights (moving least squares), radius %.0f mm | same | %.0f | |\n", o.radiusMm,
                    weightsMs);
        (void)once;
    }
    {
        const mesh::TriangleMesh m = latLongSphere(quick ? 100'000 : 500'000);
        mesh::TriangleMesh withNormals = m;
        mesh::computeAngleWeightedNormals(withNormals);
        std::vector<growth::GrowthLandmark> ls;
        double covering = 0;
        for (int v : farthestPoints(m, 20, 0, &covering)) {
            const Vec3 p = m.positions[static_cast<std::size_t>(v)];
            ls.push_back({"v" + std::to_string(v), v, {{6.0, p}, {12.0, 1.08 * p}}, std::nullopt});
        }
        growth::AutoWeightOptions o;
        o.radiusMm = 2.0 * covering;
        o.normalisation = growth::Normalisation::Everywhere;
        growth::GrowthWeights w = growth::automaticWeights(m, ls, o);
        std::vector<growth::LandmarkGrowth> g;
        for (const growth::GrowthLandmark& l : ls)
            g.push_back(growth::landmarkGrowth(growth::growthVector(l, 6.0, 12.0, growth::Interpolation::Linear),
                                               withNormals.normals[static_cast<std::size_t>(l.vertex)]));
        std::vector<Vec3> grown;
        growth::Grower(m.positions, withNormals.normals, w).grow(g, grown);
        Stopwatch watch;
        const growth::WeightBrush brush(m);
        const double brushSetupMs = watch.elapsedMs();
        // A stroke: 10 dabs of radius 10 mm, 5 mm apart, along a parallel of the sphere; add then subtract.
        std::vector<double> times;
        std::size_t touched = 0;
        for (int rep = 0; rep < 20; ++rep) {
            watch.restart();
            std::vector<int> changed;
            for (int d = 0; d < 10; ++d) {
                const double phi = 0.05 * d + 0.3 * rep;
                growth::BrushDab dab;
                dab.center = Vec3(100.0 * std::cos(phi) * 0.8, 100.0 * std::sin(phi) * 0.8, 60.0);
                dab.radiusMm = 10.0;
                dab.strength = 0.3;
                dab.mode = rep % 2 ? growth::BrushMode::Subtract : growth::BrushMode::Add;
                for (const growth::WeightChange& c :
                     brush.apply(w.layers[static_cast<std::size_t>(rep % 20)].shift, dab))
                    changed.push_back(c.vertex);
            }
            std::sort(changed.begin(), changed.end());
            changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
            growth::growVertices(m.positions, withNormals.normals, w, g, changed, grown);
            times.push_back(watch.elapsedMs());
            touched = std::max(touched, changed.size());
        }
        char what[128];
        std::snprintf(what, sizeof what, "%zu vertices; up to %zu vertices touched", m.vertexCount(), touched);
        std::printf(
            "| brush stroke: 10 dabs of 10 mm + re-grow of the touched vertices (median of 20) | %s | %.3f | <= 5 %s "
            "|\n",
            what, median(times), median(times) <= 5.0 ? "met" : "MISSED");
        std::printf("| brush set-up (vertex grid, one-rings) | same | %.0f | |\n", brushSetupMs);
    }
    return 0;
}

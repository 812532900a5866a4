// likeness_bench_segment: stage times of the `likeness segment` pipeline (volume::extractBoneSurface /
// extractSkinSurface: threshold, mask cleanup, isosurface, decimation), printed as a markdown table.
//
//   1. cthead (256 x 256 x 113, read in place from LIKENESS_SHARED_DATA or ../shared/data): skull and skin;
//   2. a synthetic 512 x 512 x 300 CT at 0.5 x 0.5 x 0.7 mm: an ellipsoidal bone shell 6 mm thick with
//      a foramen and two orbits, soft tissue around it, and a 3 mm table plate under the head that is
//      as dense as bone and must be dropped; with and without decimation to 200 k triangles.
//
// Usage: likeness_bench_segment [--quick]   (--quick: the synthetic CT at half resolution, 256 x 256 x 150)
#include <tbb/parallel_for.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/stopwatch.h"
#include "volume/nrrd_reader.h"
#include "volume/tissue_surface.h"

namespace {

using likeness::Stopwatch;
using likeness::Vec3;
using likeness::Vec3i;
namespace volume = likeness::volume;

// HU of the synthetic head at p (mm, head centred on the origin, +y anterior, +z superior).
float syntheticHu(const Vec3& p) {
    const Vec3 axes(75.0, 95.0, 80.0);  // outer skull semi-axes, mm
    const double rho = p.cwiseQuotient(axes).norm();
    const double depth = (1.0 - rho) * 80.0;                             // ~mm below the outer skull surface
    auto ramp = [](double x) { return std::clamp(x + 0.5, 0.0, 1.0); };  // 1 mm soft edge
    double hu = -1000.0 + 1040.0 * ramp(depth + 8.0);                    // air -> soft tissue, 8 mm scalp
    double bone = ramp(std::min(depth, 6.0 - depth));                    // the 6 mm shell
    const bool foramen = p.z() < -40.0 && std::hypot(p.x(), p.y() + 10.0) < 18.0;
    const bool orbit = p.y() > 60.0 && p.z() > -5.0 && p.z() < 30.0 && std::abs(std::abs(p.x()) - 32.0) < 17.0;
    if (foramen || orbit) bone = 0.0;
    hu += 960.0 * bone;
    if (std::abs(p.y() + 110.0) < 1.5) hu = 700.0;  // the table plate, behind the head
    return static_cast<float>(hu);
}

volume::Volume syntheticCt(const Vec3i& dims, const Vec3& spacing) {
    const Vec3 origin = -0.5 * spacing.cwiseProduct((dims - Vec3i::Ones()).cast<double>());
    volume::Volume v(dims, spacing, origin);
    v.setHounsfield(true);
    tbb::parallel_for(0, v.nz(), [&](int k) {
        for (int j = 0; j < v.ny(); ++j)
            for (int i = 0; i < v.nx(); ++i) v.at(i, j, k) = syntheticHu(v.indexToWorld(Vec3(i, j, k)));
    });
    return v;
}

// CPU time of the whole process (all threads), ms: with other jobs on the machine the wall-clock
// figures stretch, this one much less.
double cpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

void header() {
    std::printf(
        "| case | voxels | threshold ms | cleanup ms | isosurface ms | pieces ms | decimate ms | total ms |"
        " CPU ms | triangles | components kept |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
}

// Runs `extract` and prints its row.
template <class Extract>
void row(const char* name, const volume::Volume& ct, Extract extract) {
    const double cpu0 = cpuMs();
    const volume::TissueSurface s = extract();
    const double cpu = cpuMs() - cpu0;
    const auto& t = s.timings;
    std::printf("| %s | %d x %d x %d | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %zu | %zu of %zu |\n", name,
                ct.nx(), ct.ny(), ct.nz(), t.threshold, t.cleanup, t.isosurface, t.pieces, t.decimate, t.total(), cpu,
                s.mesh.faceCount(), s.cleanup.kept, s.cleanup.components);
    std::fflush(stdout);
}

std::string sharedData() {
    if (const char* env = std::getenv("LIKENESS_SHARED_DATA")) return env;
    return "../shared/data";
}

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    try {
        header();
        const std::string cthead = sharedData() + "/cthead/CThead.nhdr";
        if (std::filesystem::exists(cthead)) {
            Stopwatch read;
            const volume::Volume ct = volume::readNrrd(cthead);
            std::fprintf(stderr, "cthead read in %.0f ms\n", read.elapsedMs());
            volume::TissueSurfaceOptions bone;
            bone.threshold = 1300.0;  // raw units, ~HU + 1024 (README)
            row("cthead skull", ct, [&] { return volume::extractBoneSurface(ct, bone); });
            volume::TissueSurfaceOptions skin;
            skin.threshold = 600.0;
            row("cthead skin", ct, [&] { return volume::extractSkinSurface(ct, skin); });
        } else {
            std::fprintf(stderr, "%s not found: cthead rows skipped\n", cthead.c_str());
        }
        const Vec3i dims = quick ? Vec3i(256, 256, 150) : Vec3i(512, 512, 300);
        const Vec3 spacing = quick ? Vec3(1.0, 1.0, 1.4) : Vec3(0.5, 0.5, 0.7);
        Stopwatch make;
        const volume::Volume ct = syntheticCt(dims, spacing);
        std::fprintf(stderr, "synthetic CT made in %.0f ms\n", make.elapsedMs());
        volume::TissueSurfaceOptions bone;
        bone.threshold = 300.0;
        row("synthetic skull", ct, [&] { return volume::extractBoneSurface(ct, bone); });
        bone.decimate = 200000;
        row("synthetic skull, decimated", ct, [&] { return volume::extractBoneSurface(ct, bone); });
    } catch (const likeness::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}

// likeness_bench_landmarks: the automatic Rhine placement (seed 000's scheme: symmetry plane, Frankfurt
// horizontal, projections, back-projection) against a careful manual placement, per landmark.
//
// Cases (read in place from ../shared/data): mean-skull-skin (skull.obj) and cthead (the bone of CThead.nhdr at
// 1300, as `likeness segment --bone 1300`; its scan axes turned by the frame -x,-z,-y). The manual placements
// are tests/data/forensic/manual-landmarks/<case>.json (likeness-landmark-picks/1: each landmark's view and
// image point, read by hand off `likeness place --projections`; their "how" says how), back-projected onto
// the same skull. Figures: the distance (mm) from each automatic landmark to its manual one, with the Frankfurt
// estimate (the default) and without it (--no-frankfurt), mean and max per landmark over the two skulls, and
// the time of one automatic placement.
//
// Usage: likeness_bench_landmarks [--data DIR]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/stopwatch.h"
#include "forensic/landmark_picks.h"
#include "forensic/rhine_placement.h"
#include "mesh/mesh_reader.h"
#include "volume/read_volume.h"
#include "volume/tissue_surface.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

struct Result {
    std::string name;
    std::map<std::string, double> frankfurt, plain;  // landmark -> distance to the manual one, mm
    RhinePlacementReport report;
    double ms = 0;
};

std::map<std::string, double> distances(const DowelSet& automatic, const DowelSet& manual) {
    std::map<std::string, double> out;
    for (const Dowel& d : manual.dowels) {
        const Dowel* a = automatic.find(d.name);
        if (!a) throw Error("the automatic placement lacks " + d.name);
        out[d.name] = (a->position - d.position).norm();
    }
    return out;
}

double mean(const std::map<std::string, double>& m) {
    double s = 0;
    for (const auto& [k, v] : m) s += v;
    return m.empty() ? 0 : s / m.size();
}

double maximum(const std::map<std::string, double>& m) {
    double s = 0;
    for (const auto& [k, v] : m) s = std::max(s, v);
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    std::string data = std::string(LIKENESS_BENCH_SOURCE_DIR) + "/../shared/data";
    const std::string manualDir = std::string(LIKENESS_BENCH_SOURCE_DIR) + "/tests/data/forensic/manual-landmarks";
    for (int i = 1; i + 1 < argc; i += 2)
        if (!std::strcmp(argv[i], "--data")) data = argv[i + 1];
    try {
        std::vector<Result> results;
        for (const std::string name : {"mean-skull-skin", "cthead"}) {
            RhinePlacementOptions options;
            mesh::TriangleMesh mesh;
            if (name == "cthead") {
                mesh = volume::extractBoneSurface(volume::readVolume(data + "/cthead/CThead.nhdr"), {1300.0}).mesh;
                options.rotation << -1, 0, 0, 0, 0, -1, 0, -1, 0;
            } else {
                mesh = mesh::readMesh(data + "/mean-skull-skin/skull.obj");
            }
            const SkullModel skull(std::move(mesh));
            const std::string picksPath = manualDir + "/" + name + ".json";
            const DowelSet manual = backProjectPicks(skull, readLandmarkPicks(picksPath), picksPath);
            Result r;
            r.name = name;
            Stopwatch clock;
            const DowelSet automatic = placeRhineDowels(skull, options, &r.report);
            r.ms = clock.elapsedMs();
            r.frankfurt = distances(automatic, manual);
            options.frankfurt = false;
            r.plain = distances(placeRhineDowels(skull, options), manual);
            results.push_back(std::move(r));
        }

        std::printf("# likeness_bench_landmarks — automatic Rhine landmarks against the manual placement (mm)\n\n");
        for (const Result& r : results) {
            const FrankfurtEstimate& fh = r.report.frankfurt;
            std::printf("%s: placement %.0f ms; Frankfurt horizontal %s", r.name.c_str(), r.ms,
                        fh.applied ? "found and applied" : (fh.found ? "found, not applied" : "not found"));
            if (fh.found) std::printf(" (the input frame pitched %.1f deg)", fh.inputPitchDeg);
            std::printf("\n");
        }
        std::printf("\n| landmark |");
        for (const Result& r : results) std::printf(" %s | %s, no Frankfurt |", r.name.c_str(), r.name.c_str());
        std::printf(" mean | max |\n|---|");
        for (std::size_t k = 0; k < results.size(); ++k) std::printf("---:|---:|");
        std::printf("---:|---:|\n");
        for (const auto& [landmark, unused] : results.front().frankfurt) {
            (void)unused;
            std::printf("| %s |", landmark.c_str());
            double sum = 0, worst = 0;
            for (const Result& r : results) {
                const double d = r.frankfurt.at(landmark);
                std::printf(" %.1f | %.1f |", d, r.plain.at(landmark));
                sum += d;
                worst = std::max(worst, d);
            }
            std::printf(" %.1f | %.1f |\n", sum / results.size(), worst);
        }
        std::printf("| **all 32** |");
        double sum = 0, worst = 0;
        for (const Result& r : results) {
            std::printf(" %.2f (max %.1f) | %.2f (max %.1f) |", mean(r.frankfurt), maximum(r.frankfurt), mean(r.plain),
                        maximum(r.plain));
            sum += mean(r.frankfurt);
            worst = std::max(worst, maximum(r.frankfurt));
        }
        std::printf(" %.2f | %.1f |\n", sum / results.size(), worst);
    } catch (const Error& e) {
        std::fprintf(stderr, "likeness_bench_landmarks: %s\n", e.what());
        return 1;
    }
    return 0;
}

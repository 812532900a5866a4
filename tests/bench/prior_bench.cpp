// likeness_bench_prior: how many identity modes pay for themselves, and whether the face's predicted
// uncertainty is honest.
//
// On both accuracy cases (accuracy_cases.h) and both depth sources, the H-spline with the template alone
// (--prior none) and with the statistical prior of K = 5 ... 100 modes (as many as the template has; build
// one with every mode: `likeness template build ... --modes identity-modes.f32`). Figures: the face's
// symmetric mean distance to the true skin and the shares within 2.5 mm both ways (likeness eval's), the
// prior's rms misfit at the tips and |w|, and the calibration of the predicted SD (share of face vertices
// whose true skin lies within 1 and 2 SDs, against 68.3 % and 95.4 %), the time of set-up + first face.
//
// Honesty: the number of modes (and the SD the prediction misses, "missing SD": what added in quadrature
// would put 68.3 % within one SD) are chosen on mean-skull-skin, both depth sources (the tuning case: its
// rows are fits); cthead is the validation case. The table labels each row.
//
// Usage: likeness_bench_prior [--data DIR] [--template T.json] [--modes 5,10,...] [--landmark-mm D]
//        [--show-head] [--no-vault]
// (--landmark-mm: ReconstructionOptions::maxLandmarkDistanceMm, 0 associates every dowel along its line;
// --show-head: also a row for the head the exact fit starts from, the aligned template or the model head)
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "accuracy_cases.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "evaluation/evaluation.h"
#include "evaluation/uncertainty_calibration.h"
#include "forensic/assets_directory.h"
#include "methods/template_head.h"
#include "reconstruction/make_method.h"
#include "methods/reconstructor.h"
#include "spline/tessellate.h"

using namespace likeness;

namespace {

std::vector<int> parseCounts(const std::string& text) {
    std::vector<int> counts;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) counts.push_back(std::stoi(item));
    return counts;
}

}  // namespace

int main(int argc, char** argv) {
    std::string data = std::string(LIKENESS_BENCH_SOURCE_DIR) + "/../shared/data";
    std::string templatePath = std::string(LIKENESS_BENCH_SOURCE_DIR) + "/assets/templates/ict-head.json";
    std::vector<int> counts = {5, 10, 20, 30, 50, 75, 100};
    double landmarkMm = methods::ReconstructionOptions{}.maxLandmarkDistanceMm;
    bool showHead = false, vault = true;
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--show-head")) showHead = true;
        else if (!std::strcmp(argv[i], "--no-vault")) vault = false;
    for (int i = 1; i + 1 < argc; i += std::strncmp(argv[i], "--show-head", 11) && std::strcmp(argv[i], "--no-vault") ? 2 : 1) {
        if (!std::strcmp(argv[i], "--data")) data = argv[i + 1];
        else if (!std::strcmp(argv[i], "--template")) templatePath = argv[i + 1];
        else if (!std::strcmp(argv[i], "--modes")) counts = parseCounts(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--landmark-mm")) landmarkMm = std::stod(argv[i + 1]);
    }
    try {
        const methods::TemplateHead head = methods::readTemplate(templatePath);
        const int available = head.modes ? head.modes->count() : 0;
        const std::string assets = forensic::assetsDirectory();
        const forensic::TissueDepthLibrary library = forensic::TissueDepthLibrary::loadDirectory(assets + "/tissue-depth");
        const forensic::LandmarkCatalogue catalogue = forensic::loadLandmarkCatalogue(assets, "rhine");
        std::vector<bench::AccuracyCase> cases = bench::loadAccuracyCases(data);
        std::printf("# likeness_bench_prior — template %s (%d modes)\n\n", templatePath.c_str(), available);
        std::printf("| case | depths | role | prior | symmetric mean (mm) | within 2.5 mm truth→recon | within 2.5 mm "
                    "recon→truth | signed mean (mm) | prior rms at tips (mm) | \\|w\\| | within 1 SD | within 2 SD | "
                    "mean SD (mm) | missing SD (mm) | set-up + face (ms) |\n");
        std::printf("|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for (bench::AccuracyCase& c : cases) {
            bench::prepareCase(c, library, catalogue);
            reconstruction::Case rc;
            rc.skull = std::shared_ptr<const forensic::SkullModel>(std::shared_ptr<void>(), c.model.get());
            rc.dowels = c.dowels;
            rc.templateHead = std::shared_ptr<const methods::TemplateHead>(std::shared_ptr<void>(), &head);
            rc.hspline.maxLandmarkDistanceMm = landmarkMm;
            rc.hspline.vaultDowels = vault;
            for (const auto& [source, depths] : c.depthSources) {
                const char* role = c.name == "mean-skull-skin" ? "tuning (fit)" : "validation";
                std::vector<int> runs = {-1};
                for (int k : counts)
                    if (k <= available) runs.push_back(k);
                for (int k : runs) {
                    rc.prior = k < 0 ? "none" : "modes";
                    rc.modeCount = k;
                    rc.variants = {reconstruction::DepthVariant{}};
                    rc.variants[0].depths = depths;
                    Stopwatch clock;
                    const auto method = reconstruction::makeMethod(rc);
                    const methods::MethodFace face = method->face(depths);
                    const double ms = clock.elapsedMs();
                    const evaluation::Evaluation e = evaluation::evaluateReconstruction(face.mesh, c.skin, c.region.get());
                    const evaluation::RegionEvaluation& f = e.regions[0];
                    std::string prior = k < 0 ? "none" : std::to_string(k) + " modes";
                    std::string fitFigures = "– | – | – | – | – | –";
                    if (!face.sdMm.empty()) {
                        const evaluation::Calibration cal =
                            evaluation::calibrate(face.mesh, face.sdMm, *c.skinScene, c.region.get());
                        const Json& p = face.figures["prior"];
                        char buf[160];
                        std::snprintf(buf, sizeof buf, "%.2f | %.2f | %.1f %% | %.1f %% | %.2f | %.2f",
                                      p.value("rms_mm", 0.0), p.value("weights_norm", 0.0), 100 * cal.within1Sd,
                                      100 * cal.within2Sd, cal.meanSdMm, cal.missingSdMm);
                        fitFigures = buf;
                    }
                    if (const auto* r = dynamic_cast<const methods::Reconstructor*>(method.get()); r && showHead) {
                        const evaluation::Evaluation h = evaluation::evaluateReconstruction(
                            spline::tessellate(r->alignedHead(), {}), c.skin, c.region.get());
                        std::printf("| (head before the exact fit) | | | | %.2f | | | %.2f |\n", h.regions[0].symmetricMean,
                                    h.regions[0].truthToReconstruction.signedMean);
                    }
                    std::printf("| %s | %s | %s | %s | %.2f | %.1f %% | %.1f %% | %.2f | %s | %.0f |\n", c.name.c_str(),
                                source.c_str(), role, prior.c_str(), f.symmetricMean,
                                100 * f.truthToReconstruction.within2_5mm, 100 * f.reconstructionToTruth.within2_5mm,
                                f.truthToReconstruction.signedMean, fitFigures.c_str(), ms);
                    std::fflush(stdout);
                }
            }
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "likeness_bench_prior: %s\n", e.what());
        return 1;
    }
    return 0;
}

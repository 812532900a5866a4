// likeness_bench_reconstruct: the speed of a reconstruction with the default template.
//
// Case: the default template head (assets/templates/ict-head.json, or the one given) moved by a known
// similarity; a synthetic "skull" is the template surface moved inwards along its normal by a smooth
// tissue-depth field (4–12 mm), tessellated at 192 x 192; the 32 Rhine dowels stand on it under the
// template's landmarks with the field's depths. Timed: set-up (alignment, extra dowels, association,
// fitter caches), the first fit + 128 x 128 tessellation, and a variant after the first (new depths:
// fit + tessellation), with the template's statistical prior (its identity modes fitted first, then the
// exact fit) and without. Targets: set-up + first variant <= 50 ms; a variant after the first <= 10 ms with
// the prior, <= 5 ms without.
//
// Usage: likeness_bench_reconstruct [TEMPLATE.json] [--repeat N] [--show-fit]  (--show-fit: the per-level
// fit report of the variant refit)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/stopwatch.h"
#include "forensic/skin_landmarks.h"
#include "methods/reconstructor.h"
#include "methods/template_head.h"
#include "reconstruction/make_method.h"
#include "spline/tessellate.h"

using namespace likeness;

namespace {

double depthField(const Vec3& p) {
    return 8.0 + 4.0 * std::sin(0.05 * p.x()) * std::cos(0.04 * p.y());
}

struct Timing {
    double setup = 0, first = 0, variant = 0, maxTip = 0, maxAngle = 0;
    std::size_t extras = 0;
};

}  // namespace

int main(int argc, char** argv) {
    std::string templatePath = LIKENESS_BENCH_SOURCE_DIR "/assets/templates/ict-head.json";
    int repeat = 5;
    bool showFit = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
            repeat = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--show-fit"))
            showFit = true;
        else
            templatePath = argv[i];
    }
    const methods::TemplateHead head = methods::readTemplate(templatePath);
    const std::map<std::string, Vec2> landmarkUv = reconstruction::landmarkParameters(head);

    // The skull: the template pulled inwards by the depth field, then moved by a similarity.
    Similarity motion;
    motion.rotation = Eigen::AngleAxisd(0.2, Vec3(0.3, 1, 0.1).normalized()).toRotationMatrix();
    motion.scale = Vec3::Constant(0.95);
    motion.translation = Vec3(20, -15, 40);
    spline::TessellationOptions tess;
    tess.samplesU = tess.samplesV = 192;
    mesh::TriangleMesh skullMesh = spline::tessellate(head.surface, tess);
    for (std::size_t k = 0; k < skullMesh.positions.size(); ++k) {
        const Vec3 p = skullMesh.positions[k];
        skullMesh.positions[k] = motion.apply(p - depthField(p) * skullMesh.normals[k]);
    }
    skullMesh.normals.clear();
    skullMesh.uvs.clear();
    const forensic::SkullModel skull(skullMesh);
    std::vector<forensic::Dowel> dowels;
    std::vector<double> depths, fuller;
    const std::vector<std::string>& rhine = forensic::requiredSkinLandmarks();  // Rhine's 32
    for (const auto& l : head.landmarks) {
        if (std::find(rhine.begin(), rhine.end(), l.name) == rhine.end()) continue;
        const spline::SurfacePoint sp = head.surface.evaluate(l.uv.x(), l.uv.y());
        const double d = depthField(sp.position);
        forensic::Dowel dowel;
        dowel.name = l.name;
        dowel.position = motion.apply(sp.position - d * sp.normal);
        dowel.direction = (motion.rotation * sp.normal).normalized();
        dowel.hasDirection = true;
        dowels.push_back(dowel);
        depths.push_back(0.95 * d);
        fuller.push_back(0.95 * d + 3.0);
    }

    std::printf("# likeness_bench_reconstruct — template %s, %zu dowels, skull %zu faces, best of %d\n\n",
                templatePath.c_str(), dowels.size(), skull.mesh().faceCount(), repeat);
    std::printf(
        "| prior | extra dowels | count | set-up (ms) | first fit + tess (ms) | total (ms) | target | variant (ms) | "
        "target | tips max (mm) | normals max (°) |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    const int modes = head.modes ? head.modes->count() : 0;
    for (int prior = modes > 0 ? 1 : 0; prior >= 0; --prior)
    for (bool extras : {false, true}) {
        Timing best;
        best.setup = best.first = best.variant = 1e300;
        for (int r = 0; r < repeat; ++r) {
            methods::ReconstructionOptions options;
            options.extraDowels = extras;
            if (prior) options.modes = head.modes;
            Stopwatch clock;
            methods::Reconstructor recon(head.surface, landmarkUv, skull, dowels, depths, options);
            const double setup = clock.elapsedMs();
            clock.restart();
            const methods::Variant first = recon.reconstruct(depths);
            const double firstMs = clock.elapsedMs();
            clock.restart();
            const methods::Variant second = recon.reconstruct(fuller);
            const double variantMs = clock.elapsedMs();
            if (setup + firstMs < best.setup + best.first) {
                best.setup = setup;
                best.first = firstMs;
            }
            best.variant = std::min(best.variant, variantMs);
            best.extras = recon.extraDowels().size();
            if (r == 0 && showFit) std::printf("%s\n", fitting::formatFitReport(second.fit).c_str());
            for (std::size_t i = 0; i < dowels.size(); ++i) {
                best.maxTip =
                    std::max({best.maxTip, first.fit.residuals[i].distance, second.fit.residuals[i].distance});
                best.maxAngle = std::max(
                    {best.maxAngle, first.fit.residuals[i].normalAngleDeg, second.fit.residuals[i].normalAngleDeg});
            }
        }
        // Targets: a first reconstruction <= 50 ms; a variant <= 10 ms with the prior, <= 5 ms without.
        const double variantTarget = prior ? 10.0 : 5.0;
        const std::string priorName = prior ? std::to_string(modes) + " modes" : "none";
        std::printf("| %s | %s | %zu | %.1f | %.1f | %.1f | %s | %.2f | %s %.0f %s | %.4f | %.2f |\n", priorName.c_str(),
                    extras ? "on" : "off", best.extras, best.setup, best.first, best.setup + best.first,
                    best.setup + best.first <= 50 ? "≤ 50 met" : "≤ 50 MISSED", best.variant, "≤", variantTarget,
                    best.variant <= variantTarget ? "met" : "MISSED", best.maxTip, best.maxAngle);
    }
    return 0;
}

// `likeness project`: studio projects from the command line. `new` writes a project (likeness-project/1)
// for a case — by default the sample case — so the studio and the headless renders can open it; `fit`
// opens a project and fits every variant, printing the residuals at the dowel tips.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/sample_directory.h"
#include "core/stopwatch.h"
#include "studio/case_document.h"
#include "studio/document.h"

namespace likeness::cli {
namespace {

struct ProjectNewArgs {
    studio::CaseFiles files;
    std::string out;
};

int runProjectNew(ProjectNewArgs a) {
    const studio::CaseFiles sample = studio::sampleCase(sampleDirectory());
    if (a.files.skull.empty()) a.files.skull = sample.skull;
    if (a.files.dowels.empty()) a.files.dowels = sample.dowels;
    if (a.files.templateHead.empty()) a.files.templateHead = sample.templateHead;
    studio::Document doc = studio::documentFromCase(a.files);
    doc.save(a.out);
    std::printf("wrote %s: %zu dowels, %zu variants (active %s)\n", a.out.c_str(), doc.project().dowels.size(),
                doc.project().variants.variants.size(), doc.project().variants.active.c_str());
    return 0;
}

int runProjectFit(const std::string& path) {
    Stopwatch clock;
    const studio::Document doc = studio::Document::open(path);
    const std::size_t standard = doc.project().dowels.size();
    for (const studio::VariantChoice& v : doc.project().variants.variants) {
        const studio::Face& face = doc.face(v.name);
        double maxTip = 0;
        for (std::size_t i = 0; i < standard; ++i) maxTip = std::max(maxTip, face.fitted.fit.residuals[i].distance);
        std::printf("  %-12s %-42s tips max %.3f mm, fit %.1f ms, %zu faces\n", v.name.c_str(), v.table.c_str(), maxTip,
                    face.fitted.fitMs, face.mesh.faceCount());
    }
    std::printf("%s: set-up %.1f ms, %.0f ms in all\n", path.c_str(), doc.reconstructor().setupMs(), clock.elapsedMs());
    return 0;
}

}  // namespace

void addProjectCommand(CLI::App& app, Runner& run) {
    CLI::App* group = app.add_subcommand("project", "Studio projects (likeness-project/1)");
    group->require_subcommand(1);

    auto a = std::make_shared<ProjectNewArgs>();
    CLI::App* create = group->add_subcommand("new", "Write a project for a case (default: the sample case)");
    create->add_option("--skull", a->files.skull, "Skull mesh (default: the sample skull)");
    create->add_option("--scale", a->files.skullScale, "Skull mesh units -> mm")->check(CLI::PositiveNumber);
    create->add_option("--dowels", a->files.dowels, "Dowel file, likeness-dowels/1 (default: the sample case's)");
    create->add_option("--template", a->files.templateHead, "Template head (default: the sample's)");
    create->add_option("--table", a->files.table, "Depth table id of the active variant")->capture_default_str();
    create->add_option("--variants", a->files.groups, "Builds or age groups of --table, one variant each")
        ->delimiter(',');
    create->add_option("--out", a->out, "Project file to write (.likeness.json)")->required();
    create->callback([&run, a] { run = [a] { return runProjectNew(*a); }; });

    auto path = std::make_shared<std::string>();
    CLI::App* fit = group->add_subcommand("fit", "Open a project and fit every variant");
    fit->add_option("project", *path, "Project file")->required();
    fit->callback([&run, path] { run = [path] { return runProjectFit(*path); }; });
}

}  // namespace likeness::cli

// `likeness project`: studio projects from the command line. `new` writes a project (likeness-project/1)
// for a case — by default the sample case — so the studio and the headless renders can open it; `fit`
// reads a project and reconstructs every variant through the project's method, printing each face's figures
// (for the H-spline, the residuals at the dowel tips). The studio's sculpt edits are its own: `fit` reports
// the faces the method makes.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/sample_directory.h"
#include "core/stopwatch.h"
#include "project/project_case.h"
#include "project/project_file.h"
#include "reconstruction/make_method.h"

namespace likeness::cli {
namespace {

struct ProjectNewArgs {
    project::CaseFiles files;
    std::string out;
};

int runProjectNew(ProjectNewArgs a) {
    const project::CaseFiles sample = project::sampleCase(sampleDirectory());
    if (a.files.skull.empty()) a.files.skull = sample.skull;
    if (a.files.dowels.empty()) a.files.dowels = sample.dowels;
    if (a.files.templateHead.empty()) a.files.templateHead = sample.templateHead;
    const project::Project p = project::projectFromCase(a.files);
    project::writeProject(a.out, p);
    std::printf("wrote %s: %zu dowels, %zu variants (active %s)\n", a.out.c_str(), p.dowels.size(),
                p.variants.variants.size(), p.variants.active.c_str());
    return 0;
}

int runProjectFit(const std::string& path) {
    Stopwatch clock;
    const reconstruction::Case c = project::loadProjectCase(project::readProject(path), path);
    const std::unique_ptr<methods::ReconstructionMethod> method = reconstruction::makeMethod(c);
    for (const reconstruction::DepthVariant& v : c.variants) {
        const methods::MethodFace face = method->face(v.depths);
        std::printf("  %-12s %-42s %s, %zu faces\n", v.name.c_str(), v.tableId.c_str(),
                    method->faceSummary(face).c_str(), face.mesh.faceCount());
    }
    std::printf("%s (%s): set-up %.1f ms, %.0f ms in all\n", path.c_str(), methods::methodName(c.method),
                method->setupMs(), clock.elapsedMs());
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
    create->add_option("--template", a->files.templateHead, "Template head: ict (the default), makehuman, cgal, or a likeness-template/1 file");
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

// likeness — the command line: batch reconstruction, variants, growth, CT import, evaluation, rendering.
#include <cstdio>
#include <new>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "core/error.h"
#include "core/log.h"

int main(int argc, char** argv) {
    CLI::App app{"likeness — craniofacial reconstruction and growth modeller (units: mm)"};
    app.set_version_flag("--version", std::string("likeness ") + LIKENESS_VERSION);
    app.require_subcommand(1);
    bool verbose = false, quiet = false;
    app.add_flag("-v,--verbose", verbose, "Print more detail");
    app.add_flag("-q,--quiet", quiet, "Print errors only");
    likeness::cli::Runner run;
    likeness::cli::addDemoCommand(app, run);
    likeness::cli::addReconstructCommand(app, run);
    likeness::cli::addSegmentCommand(app, run);
    likeness::cli::addSnapshotCommand(app, run);
    likeness::cli::addTablesCommand(app, run);
    likeness::cli::addTemplateCommand(app, run);
    likeness::cli::addEvalCommand(app, run);
    likeness::cli::addPlaceCommand(app, run);
    likeness::cli::addGrowCommand(app, run);
    likeness::cli::addWeightsCommand(app, run);
    likeness::cli::addProjectCommand(app, run);
#ifdef LIKENESS_WITH_RENDER
    likeness::cli::addRenderCommand(app, run);
#else
    app.add_subcommand("render", "Unavailable: this likeness was built without OpenGL (LIKENESS_STUDIO=OFF)")
        ->allow_extras()
        ->callback([&run] {
            run = []() -> int {
                throw likeness::Error(
                    "this likeness was built without rendering (configure with -DLIKENESS_STUDIO=ON)");
            };
        });
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    likeness::setLogLevel(quiet     ? likeness::LogLevel::Quiet
                          : verbose ? likeness::LogLevel::Debug
                                    : likeness::LogLevel::Info);
    try {
        return run ? run() : 0;
    } catch (const likeness::Error& e) {
        std::fprintf(stderr, "likeness: error: %s\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr,
                     "likeness: error: not enough memory to finish the command (free memory or use a smaller input)\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "likeness: internal error: %s\n", e.what());
        return 2;
    }
}

#pragma once
// Each subcommand lives in its own file and registers itself on the app; parsing a subcommand
// sets `run`, which main calls after all options (global ones included) are known.

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace likeness::cli {

using Runner = std::function<int()>;

void addDemoCommand(CLI::App& app, Runner& run);
void addReconstructCommand(CLI::App& app, Runner& run);
void addSegmentCommand(CLI::App& app, Runner& run);
void addSnapshotCommand(CLI::App& app, Runner& run);
void addTablesCommand(CLI::App& app, Runner& run);
void addTemplateCommand(CLI::App& app, Runner& run);
void addEvalCommand(CLI::App& app, Runner& run);
void addPlaceCommand(CLI::App& app, Runner& run);
void addProjectCommand(CLI::App& app, Runner& run);
#ifdef LIKENESS_WITH_RENDER
void addRenderCommand(CLI::App& app, Runner& run);
#endif
void addGrowCommand(CLI::App& app, Runner& run);
void addWeightsCommand(CLI::App& app, Runner& run);

}  // namespace likeness::cli

// likeness-studio: the interactive editor, and its headless uses (renders of the window, benchmarks,
// scripted sessions). With no project it opens the sample case (LIKENESS_SAMPLE_DIR, tools/setup.sh).
#include <cstdio>
#include <new>
#include <cstdlib>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "document/case_document.h"
#include "project/project.h"
#include "render/standard_view.h"
#include "studio/headless_render.h"
#include "studio/studio_app.h"
#include "studio/studio_script.h"
#include "studio/studio_window.h"

namespace {

namespace fs = std::filesystem;
using namespace likeness;

struct Args {
    std::string project, render, view = "front", size = "1280x800", script;
    std::string step;  // 1..7 or "growth"
    int benchFrames = 0;
};

void parseSize(const std::string& text, int& width, int& height) {
    constexpr int kMax = project::kMaxImageSide;
    if (std::sscanf(text.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16 || width > kMax ||
        height > kMax)
        throw Error("--size '" + text + "': expected WxH, e.g. 1280x800 (16.." + std::to_string(kMax) + " each)");
}

document::Document startingDocument(const std::string& project) {
    if (!project.empty()) return document::Document::open(project);
    const char* env = std::getenv("LIKENESS_SAMPLE_DIR");
    const std::string sample = env && *env ? env : LIKENESS_DEFAULT_SAMPLE_DIR;
    if (fs::exists(sample + "/skull.ply"))
        return document::documentFromCase(project::sampleCase(sample));
    return document::Document();
}

int run(const Args& a) {
    int width = 1280, height = 800;
    parseSize(a.size, width, height);
    const bool headless = !a.render.empty() || a.benchFrames > 0 || !a.script.empty();
    studio::WindowOptions windowOptions;
    windowOptions.width = width;
    windowOptions.height = height;
    windowOptions.visible = !headless;
    studio::StudioWindow window(windowOptions);
    studio::StudioApp app(startingDocument(a.project), !headless);

    if (!a.script.empty()) {
        studio::ScriptOptions options;
        options.width = width;
        options.height = height;
        studio::runScript(window, app, a.script, options);
    }
    if (a.benchFrames > 0) {
        studio::HeadlessFrameOptions options;
        options.width = width;
        options.height = height;
        const studio::BenchFigures figures = studio::benchStudio(window, app, a.benchFrames, options);
        std::fputs(studio::formatBench(figures, width, height).c_str(), stdout);
    }
    if (!a.render.empty()) {
        // Shown only, not saved.
        if (a.step == "growth")
            app.setGrowthWorkspace(true);
        else if (!a.step.empty())
            app.document().edit().steps.current = std::stoi(a.step);
        app.invalidateView();
        app.refreshView();
        app.lookFrom(render::standardViewNamed(a.view));
        studio::HeadlessFrameOptions options;
        options.width = width;
        options.height = height;
        writePng(a.render, studio::renderStudioFrame(window, app, options));
        std::printf("likeness-studio: wrote %s (%dx%d, %s, %s view)\n", a.render.c_str(), width, height,
                    app.growthWorkspace() ? "Growth workspace"
                                          : ("step " + std::to_string(app.document().project().steps.current)).c_str(),
                    a.view.c_str());
    }
    if (headless) return 0;

    while (!app.quitConfirmed()) {
        if (window.closeRequested()) {
            window.setCloseRequested(false);
            app.requestQuit();
        }
        window.beginFrame();
        int fbWidth = 0, fbHeight = 0;
        window.framebufferSize(fbWidth, fbHeight);
        app.frame(fbWidth, fbHeight, window.contentScale());
        window.renderImGui(fbWidth, fbHeight);
        window.present();
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{
        "likeness-studio: reconstruct a face on a skull, step by step (Skull, Dowels, Fit, Sculpt, Variants, "
        "Compare, Export)"};
    Args a;
    cli.add_option("--project", a.project, "A project file (likeness-project/1); default: the sample case");
    cli.add_option("--render", a.render, "Render the studio window (3D view and panels) to this PNG and exit");
    cli.add_option("--view", a.view, "With --render: front, back, left, right, top or three-quarter");
    cli.add_option("--size", a.size, "Window / image size WxH in pixels");
    cli.add_option("--step", a.step,
                   "With --render: show the panels of this step (1..7) or the Growth workspace (growth)")
        ->check(CLI::IsMember({"1", "2", "3", "4", "5", "6", "7", "growth"}));
    cli.add_option("--bench-frames", a.benchFrames, "Time this many frames and the interactive edits, print a table");
    cli.add_option("--script", a.script, "Apply a likeness-studio-script/1 file (commands, renders, saves) and exit");
    CLI11_PARSE(cli, argc, argv);
    try {
        return run(a);
    } catch (const likeness::Error& e) {
        std::fprintf(stderr, "likeness-studio: %s\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "likeness-studio: not enough memory\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "likeness-studio: internal error: %s\n", e.what());
        return 2;
    }
}

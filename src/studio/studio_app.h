#pragma once
// The studio application: one document with its undo history, the 3D view and the ImGui layout — the tool
// bar always visible (open, save, undo, redo, render, the current step), the steps as tabs unlocked in
// order, the active step's panel, and a status line. Panels read the document and emit commands; a failed
// command shows its message and leaves the document unchanged. Needs a current GL 3.3 core context and an
// ImGui context (StudioWindow) for its whole life.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/png_file.h"
#include "document/command_stack.h"
#include "document/document.h"
#include "render/camera.h"
#include "render/scene_renderer.h"
#include "studio/background_job.h"
#include "studio/document_scene.h"

namespace likeness::studio {

class StudioApp {
  public:
    // Starts on `document` (e.g. Document::open or the sample document).
    // `interactive`: long work runs on a background thread; otherwise (headless renders, scripts, benches)
    // it runs to the end before the frame is drawn.
    explicit StudioApp(document::Document document, bool interactive = true);
    ~StudioApp();

    // ==== the frame ====

    // Lays out the UI for a `width` x `height` pixel framebuffer (between ImGui's backend NewFrame and
    // rendering), handles the view's mouse input, and draws the 3D view and the UI into the bound
    // framebuffer. `scale`: the UI's content scale (HiDPI).
    void frame(int width, int height, float scale = 1.0f);
    // Still frames (headless renders, screenshots) are always multisampled; interactive ones only on a
    // GPU (on a software rasteriser 4x multisampling makes a frame about 2.5 times slower).
    void setStillFrames(bool still) { stillFrames_ = still; }
    // Whether the user may leave now; otherwise the unsaved-changes prompt is opened.
    bool requestQuit();
    // True once the user confirmed leaving (from the prompt).
    bool quitConfirmed() const { return quitConfirmed_; }

    // ==== the document ====

    // Runs a command; on Error shows its message and returns false (the document is unchanged).
    bool execute(std::unique_ptr<document::Command> command);
    void undo();
    void redo();
    // Shows the Growth workspace (a tab beside the seven steps) or the steps again; the view only, not saved.
    void setGrowthWorkspace(bool on);
    bool growthWorkspace() const { return view_.growth; }
    // Goes to `step`, completing the current one when `complete` (steps unlock in order); autosaves.
    bool goToStep(int step, bool complete);
    void open(const std::string& path);
    // Saves to `path`; false (the reason in the status line) when the save failed or waits for a job.
    bool save(const std::string& path);
    document::Document& document() { return *document_; }
    document::CommandStack& history() { return *stack_; }
    // Makes sure the active face is fitted, on a background thread unless `wait`; true when it is ready.
    bool ensureFace(bool wait);
    // Waits for background work to end (headless renders, tests).
    void finishBackgroundWork();

    // ==== the view ====

    render::Camera& camera() { return camera_; }
    ViewOptions& viewOptions() { return view_; }
    // Aims the camera from a standard view of the skull's orientation, fitting what is shown.
    void lookFrom(render::StandardView view);
    // The 3D view alone as an image (Render button, turntables, sheets).
    RgbImage renderView(int width, int height, std::optional<render::StandardView> view = std::nullopt);
    // The last message shown (an error or a confirmation).
    const std::string& message() const { return message_; }
    // The milliseconds of the last document change → new meshes in the view (fit, tessellate, copy).
    double lastRefreshMs() const { return lastRefreshMs_; }
    // The skull's anatomical frame (its orientation; the default frame until it is oriented).
    AnatomicalFrame anatomicalFrame() const;
    // Marks the view's meshes stale (a view choice that needs other meshes, e.g. side by side).
    void invalidateView() { documentChanged(); }
    // Draws `scene` through `camera` (its viewport set to the size) into an image.
    RgbImage renderScene(const render::Scene& scene, render::Camera camera, int width, int height);
    // Re-reads the view's meshes from the document when it changed (fitting the face when needed).
    void refreshView();

  private:
    friend class StepPanels;
    // Each returns nothing but the tool bar, which returns its height in pixels.
    float drawToolBar(float width, float scale);
    void drawStepPanel(float top, float height, float scale);
    void drawStatus(float width, float height, float statusHeight);
    render::Scene buildScene();
    void drawPrompts();
    void handleViewInput(int width, int height);
    void documentChanged();
    void showMessage(std::string text, bool error);
    // Shows how the job just collected ended: its failure (then true) or its done message.
    bool reportJob();
    void rememberRecent(const std::string& path);

    bool interactive_ = true;
    std::unique_ptr<document::Document> document_;
    std::unique_ptr<document::CommandStack> stack_;
    render::SceneRenderer renderer_;
    render::Camera camera_;
    ViewOptions view_;
    ViewMeshes meshes_;
    bool viewStale_ = true;       // the document changed since meshes_ were read
    bool faceAttempted_ = false;  // the fit for the current change was started
    bool faceShown_ = false;      // meshes_.face is the active face
    render::Scene lastScene_;     // built for sceneRevision_ and sceneView_; shown while a job works
    std::uint64_t sceneRevision_ = ~std::uint64_t(0);
    ViewOptions sceneView_;
    std::optional<project::SkullSource> skullSource_;  // what meshes_.skull was read from
    bool aimed_ = false;
    BackgroundJob job_;
    std::string message_;
    bool messageIsError_ = false;
    bool quitConfirmed_ = false, quitPrompt_ = false, openPrompt_ = false;
    std::deque<std::string> recent_;
    std::string pathInput_;
    double lastRefreshMs_ = 0;
    std::uint64_t dragId_ = 0;
    bool dragging_ = false;
    float panelWidth_ = 380;
    bool softwareRasteriser_ = false;  // the GL context renders on the CPU (render::softwareRasteriser)
    bool stillFrames_ = false;
    // The standard view last aimed at, and the viewport and panel width it was framed for: a frame of
    // another size frames it again (the first frame, a resized window), until the user moves the camera.
    struct Aim {
        render::StandardView view;
        int width, height;
        float panelWidth;
    };
    std::optional<Aim> aim_;
    // Panel state (step_panels.cpp).
    struct PanelState;
    std::unique_ptr<PanelState> panel_;
};

}  // namespace likeness::studio

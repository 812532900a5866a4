#include "studio/studio_app.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>

#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "document/case_commands.h"
#include "mesh/mesh_topology.h"
#include "render/offscreen_target.h"
#include "studio/growth_scene.h"
#include "studio/step_panels.h"

namespace likeness::studio {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kRecentCount = 8;

// $XDG_CONFIG_HOME/likeness/recent-projects.txt (else ~/.config/...): one path a line, newest first.
std::string recentFile() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
        return std::string(xdg) + "/likeness/recent-projects.txt";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::string(home) + "/.config/likeness/recent-projects.txt";
    return {};
}

AnatomicalFrame frameOf(const document::Document& document) {
    AnatomicalFrame frame;
    if (const auto& o = document.project().orientation) {
        const Vec3 anterior = o->front.normalized();
        frame = AnatomicalFrame::fromAxes((o->up - o->up.dot(anterior) * anterior).normalized(), anterior);
    }
    return frame;
}

bool stepComplete(const document::Document& document, int step) {
    return document.project().steps.complete.count(step) > 0;
}

}  // namespace

StudioApp::StudioApp(document::Document document, bool interactive)
    : interactive_(interactive),
      document_(std::make_unique<document::Document>(std::move(document))),
      stack_(std::make_unique<document::CommandStack>(*document_)),
      panel_(StepPanels::makeState()) {
    softwareRasteriser_ = render::softwareRasteriser();
    if (const std::string file = recentFile(); !file.empty() && fs::exists(file)) {
        std::ifstream in(file);
        for (std::string line; std::getline(in, line) && recent_.size() < kRecentCount;)
            if (!line.empty()) recent_.push_back(line);
    }
    pathInput_ = document_->path();
}

StudioApp::~StudioApp() {
    job_.wait();
}

void StudioApp::showMessage(std::string text, bool error) {
    message_ = std::move(text);
    messageIsError_ = error;
}

void StudioApp::documentChanged() {
    viewStale_ = true;
    faceAttempted_ = false;
    ++meshes_.revision;
}

bool StudioApp::execute(std::unique_ptr<document::Command> command) {
    if (job_.running()) {
        showMessage("Busy: " + job_.title() + " (wait for it to finish)", true);
        return false;
    }
    const std::string name = command->name();
    try {
        stack_->execute(std::move(command));
    } catch (const std::bad_alloc&) {
        showMessage("Not enough memory for " + name + "; nothing was changed", true);
        return false;
    } catch (const std::exception& e) {
        showMessage(e.what(), true);
        return false;
    }
    documentChanged();
    if (stack_->autosaveOnStepChange()) showMessage("Saved " + document_->path(), false);
    return true;
}

void StudioApp::undo() {
    if (job_.running() || !stack_->canUndo()) return;
    showMessage("Undid " + stack_->undoName(), false);
    stack_->undo();
    documentChanged();
    stack_->autosaveOnStepChange();
}

void StudioApp::redo() {
    if (job_.running() || !stack_->canRedo()) return;
    showMessage("Redid " + stack_->redoName(), false);
    stack_->redo();
    documentChanged();
    stack_->autosaveOnStepChange();
}

void StudioApp::setGrowthWorkspace(bool on) {
    if (view_.growth == on) return;
    view_.growth = on;
    documentChanged();
}

bool StudioApp::goToStep(int step, bool complete) {
    return execute(document::setStep(step, complete));
}

void StudioApp::rememberRecent(const std::string& path) {
    const std::string absolute = fs::absolute(path).lexically_normal().string();
    std::erase(recent_, absolute);
    recent_.push_front(absolute);
    while (recent_.size() > kRecentCount) recent_.pop_back();
    const std::string file = recentFile();
    if (file.empty()) return;
    std::ostringstream text;
    for (const std::string& p : recent_) text << p << '\n';
    try {
        fs::create_directories(fs::path(file).parent_path());
        writeFileAtomic(file, text.str());
    } catch (const std::exception&) {
        // The recent list is a convenience: a read-only home folder must not stop the studio.
    }
}

void StudioApp::open(const std::string& path) {
    if (job_.running()) return;
    try {
        document::Document next = document::Document::open(path);
        stack_.reset();
        *document_ = std::move(next);
        stack_ = std::make_unique<document::CommandStack>(*document_);
        const std::uint64_t revision = meshes_.revision;
        meshes_ = {};
        meshes_.revision = revision;
        skullSource_.reset();
        aimed_ = false;
        documentChanged();
        rememberRecent(path);
        pathInput_ = path;
        showMessage("Opened " + path, false);
    } catch (const Error& e) {
        showMessage(e.what(), true);
    }
}

bool StudioApp::save(const std::string& path) {
    if (job_.running()) {
        showMessage("Busy: " + job_.title() + " (wait for it to finish, then save)", true);
        return false;
    }
    try {
        stack_->save(path);
        rememberRecent(path);
        showMessage("Saved " + path, false);
        return true;
    } catch (const std::exception& e) {
        showMessage(e.what(), true);
        return false;
    }
}

bool StudioApp::requestQuit() {
    if (!stack_->dirty()) {
        quitConfirmed_ = true;
        return true;
    }
    quitPrompt_ = true;
    return false;
}

bool StudioApp::ensureFace(bool wait) {
    const project::Project& p = document_->project();
    if (!p.skull || p.variants.active.empty() || p.dowels.empty()) return false;
    if (job_.running()) {
        if (!wait) return false;
        job_.wait();
    }
    document::Document* document = document_.get();
    const std::string beside = panel_->sideBySide ? panel_->other : std::string();
    job_.start("Fitting the face", [document, beside](const BackgroundJob::Progress& progress) {
        progress(0.1, "aligning the template and fitting " + document->project().variants.active);
        document->activeFace();
        for (const project::VariantChoice& v : document->project().variants.variants)
            if (v.name == beside && beside != document->project().variants.active) {
                progress(0.6, "fitting " + beside);
                document->face(beside);
            }
    });
    if (wait) job_.wait();
    return !job_.running();
}

void StudioApp::finishBackgroundWork() {
    job_.wait();
    if (job_.collect()) reportJob();
}

bool StudioApp::reportJob() {
    if (!job_.failure().empty()) {
        showMessage(job_.title() + ": " + job_.failure(), true);
        return true;
    }
    if (!job_.doneMessage().empty()) showMessage(job_.doneMessage(), false);
    return false;
}

void StudioApp::refreshView() {
    if (job_.running()) return;
    const bool jobEnded = job_.collect();
    bool faceFailed = jobEnded && reportJob();
    if (!viewStale_ && !jobEnded) return;
    const project::Project& p = document_->project();
    const bool wantFace =
        !view_.growth && p.steps.current >= 3 && p.skull && !p.variants.active.empty() && !p.dowels.empty();
    if (wantFace && !faceAttempted_) {
        // Fit off the UI thread (interactive) and come back here when the job ends.
        faceAttempted_ = true;
        ensureFace(!interactive_);
        if (job_.running()) return;
        if (job_.collect()) faceFailed = reportJob();
    }
    Stopwatch clock;
    meshes_.face.reset();
    meshes_.second.reset();
    meshes_.faceHeatMap = false;
    meshes_.initial.reset();
    meshes_.grown.reset();
    faceShown_ = false;
    try {
        // The skull is copied (and uploaded) again only when it changes.
        if (p.steps.current == 1 && panel_->ctPreview) {
            meshes_.skull = panel_->ctPreview;
            meshes_.skullClosed = false;
            skullSource_.reset();
        } else if (!p.skull) {
            meshes_.skull.reset();
            skullSource_.reset();
        } else if (!meshes_.skull || skullSource_ != p.skull) {
            meshes_.skull = std::make_shared<const mesh::TriangleMesh>(document_->skull().mesh());
            meshes_.skullClosed = mesh::isClosedOutward(*meshes_.skull);
            skullSource_ = p.skull;
        }
        if (view_.growth && p.growth) StepPanels::growthMeshes(*this, meshes_);
        if (wantFace && !faceFailed) {
            meshes_.face = StepPanels::faceMesh(*this, meshes_.faceHeatMap);
            meshes_.second = StepPanels::secondFace(*this);
            faceShown_ = true;
        }
    } catch (const Error& e) {
        showMessage(e.what(), true);
    }
    viewStale_ = false;
    faceAttempted_ = false;
    ++meshes_.revision;
    lastRefreshMs_ = clock.elapsedMs();
    if (!aimed_ && (meshes_.skull || meshes_.face || meshes_.initial)) {
        // The first meshes: aim from the view asked for before they existed (a script, --view), else the front.
        lookFrom(aim_ ? aim_->view : render::StandardView::Front);
        aimed_ = true;
    }
}

void StudioApp::lookFrom(render::StandardView view) {
    camera_.lookFrom(view, frameOf(*document_));
    render::Scene scene = buildScene();
    camera_.fit(scene.bounds(), 1.15);
    // The step panel covers the left of the window: centre the head in what is left of it.
    camera_.pan(0.5 * panelWidth_, 0);
    aim_ = Aim{view, camera_.width(), camera_.height(), panelWidth_};
}

render::Scene StudioApp::buildScene() {
    if (job_.running() || (sceneRevision_ == meshes_.revision && sceneView_ == view_)) return lastScene_;
    sceneRevision_ = meshes_.revision;
    sceneView_ = view_;
    try {
        if (view_.growth && meshes_.initial)
            lastScene_ = growthScene(*document_, meshes_, view_);
        else
            lastScene_ = documentScene(*document_, meshes_, view_, faceShown_);
    } catch (const Error& e) {
        showMessage(e.what(), true);
        lastScene_ = documentScene(*document_, meshes_, view_, false);
    }
    return lastScene_;
}

AnatomicalFrame StudioApp::anatomicalFrame() const {
    return frameOf(*document_);
}

RgbImage StudioApp::renderScene(const render::Scene& scene, render::Camera camera, int width, int height) {
    camera.setViewport(width, height);
    render::OffscreenTarget target(width, height);
    target.bind();
    renderer_.render(scene, camera);
    RgbImage image = target.read();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

RgbImage StudioApp::renderView(int width, int height, std::optional<render::StandardView> view) {
    refreshView();
    const render::Scene scene = buildScene();
    render::Camera camera = camera_;
    if (view) {
        camera.lookFrom(*view, frameOf(*document_));
        camera.setViewport(width, height);
        camera.fit(scene.bounds(), 1.1);
    }
    return renderScene(scene, camera, width, height);
}

void StudioApp::frame(int width, int height, float scale) {
    camera_.setViewport(std::max(width, 1), std::max(height, 1));
    refreshView();
    ImGui::NewFrame();
    // A drag refits with the cached set-up (Document::setDragPreview); releasing the button builds the
    // set-up for the moved dowels, off the UI thread like every fit.
    if (interactive_ && !job_.running()) {
        const bool held = ImGui::IsMouseDown(ImGuiMouseButton_Left);
        if (held != document_->dragPreview()) {
            document_->setDragPreview(held);
            if (!held && document_->previewed()) documentChanged();
        }
    }
    panelWidth_ = 380.0f * scale;
    if (aim_ && (aim_->width != camera_.width() || aim_->height != camera_.height() || aim_->panelWidth != panelWidth_))
        lookFrom(aim_->view);
    const float toolBarHeight = drawToolBar(static_cast<float>(width), scale);
    const float statusHeight = ImGui::GetFrameHeightWithSpacing() + 2 * ImGui::GetStyle().WindowPadding.y;
    drawStepPanel(toolBarHeight, static_cast<float>(height) - toolBarHeight - statusHeight, scale);
    drawStatus(static_cast<float>(width), static_cast<float>(height), statusHeight);
    drawPrompts();
    handleViewInput(width, height);
    ImGui::Render();
    // The 3D view is seen right of the step panel, between the tool bar and the status line.
    render::FrameOptions options;
    options.multisample = stillFrames_ || !softwareRasteriser_;
    const int left = static_cast<int>(panelWidth_), bottom = static_cast<int>(statusHeight);
    options.visible = std::array<int, 4>{left, bottom, width - left, height - bottom - static_cast<int>(toolBarHeight)};
    renderer_.render(buildScene(), camera_, options);
}

float StudioApp::drawToolBar(float width, float scale) {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(width, 0));
    ImGui::Begin("##toolbar", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoSavedSettings);
    const bool busy = job_.running();
    ImGui::BeginDisabled(busy);
    ImGui::SetNextItemWidth(320 * scale);
    ImGui::InputTextWithHint("##path", "project.likeness.json", &pathInput_);
    ImGui::SameLine();
    if (ImGui::Button("Open")) {
        if (stack_->dirty())
            openPrompt_ = true;
        else
            open(pathInput_);
    }
    ImGui::SameLine();
    if (ImGui::Button("Recent")) ImGui::OpenPopup("recent");
    if (ImGui::BeginPopup("recent")) {
        if (recent_.empty()) ImGui::TextDisabled("No recent projects");
        for (const std::string& p : recent_)
            if (ImGui::Selectable(p.c_str())) pathInput_ = p;
        ImGui::EndPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Save")) save(pathInput_);
    ImGui::SameLine();
    ImGui::BeginDisabled(!stack_->canUndo());
    if (ImGui::Button("Undo")) undo();
    if (stack_->canUndo() && ImGui::IsItemHovered()) ImGui::SetTooltip("Undo %s (Ctrl+Z)", stack_->undoName().c_str());
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!stack_->canRedo());
    if (ImGui::Button("Redo")) redo();
    if (stack_->canRedo() && ImGui::IsItemHovered()) ImGui::SetTooltip("Redo %s (Ctrl+Y)", stack_->redoName().c_str());
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Render")) StepPanels::renderCurrentView(*this);
    ImGui::EndDisabled();
    ImGui::SameLine();
    const project::Project& p = document_->project();
    if (view_.growth)
        ImGui::Text("  Growth workspace%s", stack_->dirty() ? "   (unsaved changes)" : "");
    else
        ImGui::Text("  Step %d of %d: %s%s", p.steps.current, project::kStepCount, project::stepName(p.steps.current),
                    stack_->dirty() ? "   (unsaved changes)" : "");

    // The steps as tabs: a step opens once every step before it is complete.
    if (ImGui::BeginTabBar("steps", ImGuiTabBarFlags_NoTooltip)) {
        for (int step = 1; step <= project::kStepCount; ++step) {
            bool unlocked = true;
            for (int k = 1; k < step; ++k) unlocked = unlocked && stepComplete(*document_, k);
            const std::string label = std::to_string(step) + " " + project::stepName(step) +
                                      (stepComplete(*document_, step) ? " (done)" : "") + "###step" +
                                      std::to_string(step);
            ImGui::BeginDisabled(!unlocked || busy);
            const ImGuiTabItemFlags flags =
                step == p.steps.current && !view_.growth ? ImGuiTabItemFlags_SetSelected : 0;
            const bool open = ImGui::BeginTabItem(label.c_str(), nullptr, flags);
            // Only a click changes the step: ImGui's selected tab follows SetSelected a frame late.
            if (ImGui::IsItemClicked() && unlocked) {
                setGrowthWorkspace(false);
                if (step != p.steps.current) goToStep(step, false);
            }
            if (open) ImGui::EndTabItem();
            ImGui::EndDisabled();
        }
        // The Growth workspace: beside the steps, not one of them (open whenever there is a skull).
        ImGui::BeginDisabled(busy || (!p.skull && !p.growth));
        const bool growthOpen =
            ImGui::BeginTabItem("Growth###growth", nullptr, view_.growth ? ImGuiTabItemFlags_SetSelected : 0);
        if (ImGui::IsItemClicked()) setGrowthWorkspace(true);
        if (growthOpen) ImGui::EndTabItem();
        ImGui::EndDisabled();
        ImGui::EndTabBar();
    }
    const float height = ImGui::GetWindowHeight();
    ImGui::End();
    return height;
}

void StudioApp::drawStepPanel(float top, float height, float scale) {
    (void)scale;
    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(panelWidth_, height));
    const project::Project& p = document_->project();
    const std::string title = std::string(view_.growth ? "Growth" : project::stepName(p.steps.current)) + "###panel";
    ImGui::Begin(title.c_str(), nullptr,
                 ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);
    if (job_.running()) {
        ImGui::TextWrapped("%s", job_.title().c_str());
        ImGui::ProgressBar(static_cast<float>(job_.progress()), ImVec2(-1, 0));
        ImGui::TextWrapped("%s", job_.status().c_str());
    } else {
        StepPanels::draw(*this, p.steps.current);
    }
    ImGui::End();
}

void StudioApp::drawStatus(float width, float height, float statusHeight) {
    ImGui::SetNextWindowPos(ImVec2(0, height - statusHeight));
    ImGui::SetNextWindowSize(ImVec2(width, statusHeight));
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoSavedSettings);
    if (!message_.empty())
        ImGui::TextColored(messageIsError_ ? ImVec4(1.0f, 0.45f, 0.4f, 1) : ImVec4(0.6f, 0.9f, 0.6f, 1), "%s",
                           message_.c_str());
    else
        ImGui::TextDisabled(
            "Right drag: orbit   Middle drag / Shift+right drag: pan   Wheel: zoom   F/L/R/T: views   O: orthographic");
    ImGui::End();
}

void StudioApp::drawPrompts() {
    if (quitPrompt_ || openPrompt_) ImGui::OpenPopup("Unsaved changes");
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("The project has unsaved changes.");
        if (ImGui::Button("Save")) {
            save(pathInput_);
            if (!stack_->dirty()) {
                if (quitPrompt_) quitConfirmed_ = true;
                if (openPrompt_) open(pathInput_);
            }
            quitPrompt_ = openPrompt_ = false;
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard")) {
            if (quitPrompt_) quitConfirmed_ = true;
            if (openPrompt_) open(pathInput_);
            quitPrompt_ = openPrompt_ = false;
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            quitPrompt_ = openPrompt_ = false;
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

void StudioApp::handleViewInput(int width, int height) {
    (void)width;
    (void)height;
    ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureKeyboard) {
        if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) io.KeyShift ? redo() : undo();
        if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) redo();
        if (io.KeyCtrl && ImGui::IsKeyPressed('S')) save(pathInput_);
        if (!io.KeyCtrl) {
            if (ImGui::IsKeyPressed('F')) lookFrom(render::StandardView::Front);
            if (ImGui::IsKeyPressed('L')) lookFrom(render::StandardView::Left);
            if (ImGui::IsKeyPressed('R')) lookFrom(render::StandardView::Right);
            if (ImGui::IsKeyPressed('T')) lookFrom(render::StandardView::ThreeQuarter);
            if (ImGui::IsKeyPressed('O')) camera_.setOrthographic(!camera_.orthographic());
            if (ImGui::IsKeyPressed('W')) view_.wireframe = !view_.wireframe;
        }
    }
    if (io.WantCaptureMouse) return;
    const ImVec2 delta = io.MouseDelta;
    const float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) ||
        (io.KeyShift && ImGui::IsMouseDragging(ImGuiMouseButton_Right))) {
        camera_.pan(delta.x * sx, delta.y * sy);
        aim_.reset();
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
        camera_.orbit(-0.4 * delta.x, 0.4 * delta.y);
        aim_.reset();
    }
    if (io.MouseWheel != 0) {
        camera_.zoom(std::pow(1.1, io.MouseWheel));
        aim_.reset();
    }
    if (job_.running() || !ImGui::IsMousePosValid()) return;  // the job owns the document until it ends
    const Vec2 pixel(io.MousePos.x * sx, io.MousePos.y * sy);
    StepPanels::viewMouse(*this, pixel);
}

}  // namespace likeness::studio

// GLFW window, GL 3.3 core context and Dear ImGui (GLFW + OpenGL 3 backends compiled from the Debian
// package's example sources, see CMakeLists.txt).
#include "studio/studio_window.h"

#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "core/error.h"
#include "render/scene_renderer.h"

namespace likeness::studio {
namespace {

std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown error";
}

}  // namespace

StudioWindow::StudioWindow(const WindowOptions& options) {
    if (!glfwInit())
        throw Error("likeness-studio: GLFW cannot start (" + lastGlfwError() +
                    "); without a display, run it under xvfb-run");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // Multisampling for the window on screen (on a GPU, below); headless renders draw into a multisampled
    // off-screen target.
    glfwWindowHint(GLFW_SAMPLES, options.visible ? 4 : 0);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    const auto open = [&] {
        window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
        if (!window_) {
            const std::string why = lastGlfwError();
            glfwTerminate();
            throw Error("likeness-studio: no OpenGL 3.3 core window (" + why + ")");
        }
        glfwMakeContextCurrent(window_);
    };
    open();
    if (options.visible && render::softwareRasteriser()) {
        // A CPU rasteriser (llvmpipe under Xvfb) fills a 4x window about 2.5 times slower: interactive
        // frames get one sample per pixel; still renders keep their multisampled off-screen targets.
        glfwDestroyWindow(window_);
        glfwWindowHint(GLFW_SAMPLES, 0);
        open();
    }
    glfwSwapInterval(1);
    float sx = 1, sy = 1;
    glfwGetWindowContentScale(window_, &sx, &sy);
    scale_ = std::max(1.0f, std::max(sx, sy));

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed: panels dock to the window's edges
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(scale_);
    ImFontConfig font;
    font.SizePixels = 13.0f * scale_;
    io.Fonts->AddFontDefault(&font);
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

StudioWindow::~StudioWindow() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool StudioWindow::closeRequested() const {
    return glfwWindowShouldClose(window_);
}

void StudioWindow::setCloseRequested(bool close) {
    glfwSetWindowShouldClose(window_, close ? GLFW_TRUE : GLFW_FALSE);
}

void StudioWindow::beginFrame(double timeoutSeconds) {
    if (timeoutSeconds > 0)
        glfwWaitEventsTimeout(timeoutSeconds);
    else
        glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
}

void StudioWindow::renderImGui(int width, int height) {
    glViewport(0, 0, width, height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void StudioWindow::present() {
    glfwSwapBuffers(window_);
}

void StudioWindow::framebufferSize(int& width, int& height) const {
    glfwGetFramebufferSize(window_, &width, &height);
}

void StudioWindow::setTitle(const std::string& title) {
    glfwSetWindowTitle(window_, title.c_str());
}

}  // namespace likeness::studio

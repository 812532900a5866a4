#pragma once
// The studio's window: GLFW with an OpenGL 3.3 core context (vsync, HiDPI content scale) and Dear ImGui on
// it (GLFW and OpenGL 3 backends). Hidden for headless renders, which draw into an off-screen target
// instead (headless_render.h). One per process; the GL context is current on the creating thread.

#include <string>

struct GLFWwindow;

namespace likeness::studio {

struct WindowOptions {
    int width = 1280, height = 800;  // screen coordinates
    bool visible = true;             // false: a hidden window whose context draws off screen
    std::string title = "Likeness Studio";
};

class StudioWindow {
  public:
    // Opens the window and its context and sets ImGui up, scaled by the monitor's content scale. Throws
    // Error when GLFW cannot start (no display: run under xvfb-run) or offers no GL 3.3 core context.
    explicit StudioWindow(const WindowOptions& options = {});
    ~StudioWindow();
    StudioWindow(const StudioWindow&) = delete;
    StudioWindow& operator=(const StudioWindow&) = delete;

    // Whether the user asked to close (the close button); the studio may refuse (unsaved changes).
    bool closeRequested() const;
    void setCloseRequested(bool close);
    // Processes pending events (waiting up to `timeoutSeconds` when > 0) and starts an ImGui frame.
    void beginFrame(double timeoutSeconds = 0);
    // Renders ImGui's draw data into the bound framebuffer over `width` x `height` pixels.
    void renderImGui(int width, int height);
    // Presents the back buffer (vsync).
    void present();
    // Framebuffer size in pixels (HiDPI: larger than the window's screen coordinates).
    void framebufferSize(int& width, int& height) const;
    // The monitor's content scale the UI was sized for (1 on a plain screen).
    float contentScale() const { return scale_; }
    void setTitle(const std::string& title);
    GLFWwindow* handle() const { return window_; }

  private:
    GLFWwindow* window_ = nullptr;
    float scale_ = 1.0f;
};

}  // namespace likeness::studio

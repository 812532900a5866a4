// EGL 1.5 off-screen contexts: EGL_MESA_platform_surfaceless needs neither a window system nor a
// device node; EGL_KHR_surfaceless_context lets the context be current without a surface (else a 1 × 1
// pbuffer is made). libepoxy aborts the process when it cannot load libEGL, so its presence is checked
// first with dlopen. One display serves every context of the process.
#include "render/offscreen_context.h"

#include <dlfcn.h>

#include <cstdio>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "core/error.h"

namespace likeness::render {
namespace {

std::string eglErrorText(const std::string& what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
    return what + " (EGL error " + code + ")";
}

struct OpenedDisplay {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string kind;
};

bool initialize(EGLDisplay display) {
    EGLint major = 0, minor = 0;
    return display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor) == EGL_TRUE;
}

OpenedDisplay openDisplay() {
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
        const EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (initialize(d)) return {d, "EGL surfaceless"};
    }
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (eglQueryDevicesEXT(8, devices, &count) == EGL_TRUE)
            for (EGLint i = 0; i < count; ++i) {
                const EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (initialize(d)) return {d, "EGL device " + std::to_string(i)};
            }
    }
    const EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (initialize(d)) return {d, "EGL default display"};
    throw Error(eglErrorText("no EGL display could be initialised (surfaceless, device or default)"));
}

// The process's display, opened once and never terminated: eglTerminate would end it for every context on
// it, and unloading the driver at exit leaves Mesa's own allocations unreachable (LeakSanitizer reports them).
const OpenedDisplay& sharedDisplay() {
    static const OpenedDisplay display = openDisplay();
    return display;
}

}  // namespace

struct OffscreenContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    std::string description;

    void release() {
        if (display == EGL_NO_DISPLAY) return;
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
        eglReleaseThread();
        display = EGL_NO_DISPLAY;
    }
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {
    if (!dlopen("libEGL.so.1", RTLD_LAZY | RTLD_GLOBAL))
        throw Error("libEGL.so.1 not found: off-screen rendering needs the packages libegl1 and libegl-mesa0");
    const OpenedDisplay& opened = sharedDisplay();
    impl_->display = opened.display;
    try {
        if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw Error(eglErrorText("EGL offers no desktop OpenGL"));
        const bool surfaceless = epoxy_has_egl_extension(impl_->display, "EGL_KHR_surfaceless_context");
        const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                           surfaceless ? 0 : EGL_PBUFFER_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configs = 0;
        if (eglChooseConfig(impl_->display, configAttributes, &config, 1, &configs) != EGL_TRUE || configs == 0)
            throw Error(eglErrorText("EGL offers no configuration for desktop OpenGL"));
        // clang-format off
        const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3,  // attribute, value pairs
                                            EGL_CONTEXT_MINOR_VERSION, 3,
                                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                            EGL_NONE};
        // clang-format on
        impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, contextAttributes);
        if (impl_->context == EGL_NO_CONTEXT)
            throw Error(eglErrorText("EGL could not create an OpenGL 3.3 core context"));
        if (!surfaceless) {
            const EGLint pbufferAttributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            impl_->surface = eglCreatePbufferSurface(impl_->display, config, pbufferAttributes);
            if (impl_->surface == EGL_NO_SURFACE) throw Error(eglErrorText("EGL could not create a pbuffer"));
        }
        makeCurrent();
        impl_->description = std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) + ", " +
                             reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ", " + opened.kind;
    } catch (...) {
        impl_->release();
        throw;
    }
}

OffscreenContext::~OffscreenContext() {
    impl_->release();
}

void OffscreenContext::makeCurrent() const {
    if (eglMakeCurrent(impl_->display, impl_->surface, impl_->surface, impl_->context) != EGL_TRUE)
        throw Error(eglErrorText("EGL could not make the off-screen context current"));
}

const std::string& OffscreenContext::description() const {
    return impl_->description;
}

}  // namespace likeness::render

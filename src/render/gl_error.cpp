#include "render/gl_error.h"

#include <cstdio>

#include <epoxy/gl.h>

#include "core/error.h"

namespace likeness::render {
namespace {

std::string errorName(GLenum code) {
    switch (code) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        default:
            return "0x" + [code] {
                char text[16];
                std::snprintf(text, sizeof text, "%04x", code);
                return std::string(text);
            }();
    }
}

}  // namespace

void checkGlError(const std::string& what) {
    std::string names;
    // A lost context keeps reporting errors; stop after a few.
    for (int i = 0; i < 8; ++i) {
        const GLenum code = glGetError();
        if (code == GL_NO_ERROR) break;
        names += (names.empty() ? "" : ", ") + errorName(code);
    }
    if (!names.empty()) throw Error("OpenGL error " + names + " while " + what);
}

}  // namespace likeness::render

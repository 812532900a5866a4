#include "render/offscreen_target.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include <epoxy/gl.h>

#include "core/error.h"
#include "render/gl_error.h"

namespace likeness::render {
namespace {

void requireComplete(const std::string& what) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error("the " + what + " framebuffer is incomplete (status 0x" + [status] {
            char text[16];
            std::snprintf(text, sizeof text, "%04x", status);
            return std::string(text);
        }() + ")");
}

}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(std::max(samples, 1)) {
    GLint maxSize = 0, maxSamples = 1;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (width < 1 || height < 1 || width > maxSize || height > maxSize)
        throw Error("image size " + std::to_string(width) + " x " + std::to_string(height) + " is not between 1 and " +
                    std::to_string(maxSize) + " pixels a side");
    samples_ = std::min(samples_, std::max(maxSamples, 1));
    if (samples_ == 1) samples_ = 0;  // plain renderbuffers
    try {
        glGenFramebuffers(1, &drawFbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
        glGenRenderbuffers(1, &colour_);
        glBindRenderbuffer(GL_RENDERBUFFER, colour_);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
        glGenRenderbuffers(1, &depth_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        requireComplete("off-screen");
        if (samples_ > 0) {
            glGenFramebuffers(1, &resolveFbo_);
            glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
            glGenRenderbuffers(1, &resolveColour_);
            glBindRenderbuffer(GL_RENDERBUFFER, resolveColour_);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColour_);
            requireComplete("resolve");
        }
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
        checkGlError("creating a " + std::to_string(width) + " x " + std::to_string(height) + " off-screen target");
    } catch (...) {
        release();
        throw;
    }
    samples_ = std::max(samples_, 1);
}

OffscreenTarget::~OffscreenTarget() {
    release();
}

void OffscreenTarget::release() {
    const GLuint renderbuffers[] = {colour_, depth_, resolveColour_};
    glDeleteRenderbuffers(3, renderbuffers);
    const GLuint framebuffers[] = {drawFbo_, resolveFbo_};
    glDeleteFramebuffers(2, framebuffers);
    colour_ = depth_ = resolveColour_ = drawFbo_ = resolveFbo_ = 0;
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
}

RgbImage OffscreenTarget::read() const {
    GLuint source = drawFbo_;
    if (resolveFbo_ != 0) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        source = resolveFbo_;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const std::size_t row = 3 * static_cast<std::size_t>(width_);
    std::vector<std::uint8_t> bottomUp(row * height_);
    glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, bottomUp.data());
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    checkGlError("reading back the image");
    RgbImage image;
    image.width = width_;
    image.height = height_;
    image.rgb.resize(bottomUp.size());
    for (int y = 0; y < height_; ++y) std::memcpy(&image.rgb[y * row], &bottomUp[(height_ - 1 - y) * row], row);
    return image;
}

}  // namespace likeness::render

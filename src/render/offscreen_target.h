#pragma once
// A framebuffer to render into without a window, at any size: RGBA8 colour and 24-bit depth,
// multisampled when asked and supported, resolved into a single-sampled framebuffer on read. Needs a
// current GL 3.3 core context for its whole life.

#include "core/png_file.h"

namespace likeness::render {

class OffscreenTarget {
  public:
    // `samples` per pixel (1: none) is lowered to what the driver offers (GL_MAX_SAMPLES). Throws Error when
    // the size exceeds GL_MAX_RENDERBUFFER_SIZE or the framebuffer is incomplete.
    OffscreenTarget(int width, int height, int samples = 4);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // Binds the framebuffer for drawing.
    void bind() const;
    // Resolves the samples and reads the image back, rows from the top (matching Camera pixels). Throws
    // Error on a GL error.
    RgbImage read() const;

    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }

  private:
    void release();

    int width_, height_, samples_;
    unsigned drawFbo_ = 0, colour_ = 0, depth_ = 0;  // multisampled (or single-sampled) target
    unsigned resolveFbo_ = 0, resolveColour_ = 0;    // single-sampled copy when multisampled
};

}  // namespace likeness::render

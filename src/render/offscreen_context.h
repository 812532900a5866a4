#pragma once
// A headless OpenGL 3.3 core context: EGL on Mesa's surfaceless platform (else an EGL device, else the
// default EGL display), loaded through libepoxy. Needs no X server and no GPU (Mesa's llvmpipe renders on
// the CPU). The renderer never depends on it: it only needs some current GL 3.3 core context, which the
// studio gets from its window instead. Draw into an OffscreenTarget.

#include <memory>
#include <string>

namespace likeness::render {

class OffscreenContext {
  public:
    // Creates the context and makes it current on the calling thread. Throws Error when libEGL is missing
    // or EGL offers no display or no OpenGL 3.3 core context.
    OffscreenContext();
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    // Makes the context current on the calling thread (one thread at a time).
    void makeCurrent() const;
    // What was created, e.g. "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), EGL
    // surfaceless".
    const std::string& description() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace likeness::render

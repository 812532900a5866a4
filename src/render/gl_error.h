#pragma once
// OpenGL errors as likeness::Error: the render layer checks glGetError after each step it takes and
// names that step, so a failure reads "OpenGL error GL_OUT_OF_MEMORY while uploading mesh 'face'".

#include <string>

namespace likeness::render {

// Drains glGetError and throws Error("OpenGL error <names> while <what>") when any error was queued.
// Precondition: a current GL context. Cheap (no pipeline flush on Mesa).
void checkGlError(const std::string& what);

}  // namespace likeness::render

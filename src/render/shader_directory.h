#pragma once
// Where the GLSL files of shaders/ are found at run time.

#include <string>

namespace likeness::render {

// LIKENESS_SHADERS when set (it must be a folder), else the source tree's shaders/, else
// <executable>/../share/likeness/shaders. Throws Error listing what was tried.
std::string shaderDirectory();

}  // namespace likeness::render

#pragma once
// Where a folder of run-time files (assets, shaders) is found: an environment variable, the source tree, or
// beside an installed executable.

#include <string>

namespace likeness {

// The folder named by the environment variable `variable` when set (it must be a folder), else `sourceDir`
// when it is one ("" to skip), else <executable>/../share/likeness/<installedName>. Throws Error listing
// what was tried and naming the variable.
std::string resourceDirectory(const std::string& variable, const std::string& sourceDir,
                              const std::string& installedName);

}  // namespace likeness

#include "core/resource_directory.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"

namespace likeness {

std::string resourceDirectory(const std::string& variable, const std::string& sourceDir,
                              const std::string& installedName) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (const char* env = std::getenv(variable.c_str()); env && *env) {
        if (!fs::is_directory(env, ec)) throw Error(variable + "=" + env + ": not a directory");
        return env;
    }
    std::string tried;
    if (!sourceDir.empty()) {
        if (fs::is_directory(sourceDir, ec)) return sourceDir;
        tried += sourceDir;
    }
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "likeness" / installedName;
        if (fs::is_directory(installed, ec)) return installed.string();
        tried += (tried.empty() ? "" : ", ") + installed.string();
    }
    throw Error(installedName + " directory not found (tried " + tried + "); set " + variable);
}

}  // namespace likeness

#include "render/shader_directory.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"

namespace likeness::render {

std::string shaderDirectory() {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (const char* env = std::getenv("LIKENESS_SHADERS"); env && *env) {
        if (!fs::is_directory(env, ec)) throw Error(std::string("LIKENESS_SHADERS=") + env + ": not a directory");
        return env;
    }
    std::string tried;
    if (fs::is_directory(LIKENESS_SOURCE_SHADER_DIR, ec)) return LIKENESS_SOURCE_SHADER_DIR;
    tried += LIKENESS_SOURCE_SHADER_DIR;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "likeness" / "shaders";
        if (fs::is_directory(installed, ec)) return installed.string();
        tried += ", " + installed.string();
    }
    throw Error("shader directory not found (tried " + tried + "); set LIKENESS_SHADERS");
}

}  // namespace likeness::render

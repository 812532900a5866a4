#include "forensic/assets_directory.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"

namespace likeness::forensic {

std::string assetsDirectory() {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (const char* env = std::getenv("LIKENESS_ASSETS"); env && *env) {
        if (!fs::is_directory(env, ec)) throw Error(std::string("LIKENESS_ASSETS=") + env + ": not a directory");
        return env;
    }
    std::string tried;
#ifdef LIKENESS_SOURCE_ASSETS_DIR
    if (fs::is_directory(LIKENESS_SOURCE_ASSETS_DIR, ec)) return LIKENESS_SOURCE_ASSETS_DIR;
    tried += LIKENESS_SOURCE_ASSETS_DIR;
#endif
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "likeness" / "assets";
        if (fs::is_directory(installed, ec)) return installed.string();
        tried += (tried.empty() ? "" : ", ") + installed.string();
    }
    throw Error("assets directory not found (tried " + tried + "); set LIKENESS_ASSETS");
}

}  // namespace likeness::forensic

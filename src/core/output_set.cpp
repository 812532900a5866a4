#include "core/output_set.h"

#include <filesystem>

#include "core/error.h"

namespace likeness {

namespace fs = std::filesystem;

bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    const fs::path pa = fs::weakly_canonical(fs::absolute(a), ec);
    const fs::path pb = fs::weakly_canonical(fs::absolute(b), ec);
    if (pa == pb) return true;
    return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

OutputSet::OutputSet(std::vector<std::string> inputs) {
    for (std::string& in : inputs)
        if (!in.empty()) inputs_.push_back(std::move(in));
}

std::string OutputSet::stage(const std::string& path) {
    for (const std::string& in : inputs_)
        if (sameFile(path, in)) throwFileError(path, "is also an input (" + in + "); choose another output name");
    for (const std::string& out : targets_)
        if (sameFile(path, out)) throwFileError(path, "is named twice as an output");
    const fs::path folder = fs::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty() && !fs::is_directory(folder, ec))
        throwFileError(path, "cannot be written: the folder " + folder.string() + " does not exist");
    if (fs::is_directory(path, ec)) throwFileError(path, "is a folder; an output must be a file name");
    removeStaleTemporaries(path);
    targets_.push_back(path);
    staged_.emplace_back(path);
    return staged_.back().path();
}

void OutputSet::commit() {
    std::error_code ec;
    for (std::size_t k = 0; k < targets_.size(); ++k)
        if (!fs::is_regular_file(staged_[k].path(), ec))
            throwFileError(targets_[k], "was not written; no output was replaced");
    for (std::size_t k = 0; k < targets_.size(); ++k) {
        fs::rename(staged_[k].path(), targets_[k], ec);
        if (ec) throwFileError(targets_[k], "cannot be put in place: " + ec.message());
        staged_[k].release();
    }
}

}  // namespace likeness

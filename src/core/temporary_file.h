#pragma once
// Temporary files that do not outlive the process. A registered temporary is removed when its
// TemporaryFile goes out of scope unreleased, and by a SIGINT/SIGTERM handler before the signal's
// default action; a run killed outright (SIGKILL) leaves its temporaries, and the next run that writes
// beside them removes those whose process has ended (removeStaleTemporaries).

#include <string>

namespace likeness {

// The temporary name beside `path` for this process: "<dir>/<stem>.tmp-<pid>-<random><extension>". It keeps
// the extension, so a writer that picks the format by extension writes the same format.
std::string temporaryPathFor(const std::string& path);

// Removes the temporaries beside `path` ("<stem>.tmp-<pid>-...<extension>") left by processes that are no
// longer running. Returns how many it removed; never throws.
int removeStaleTemporaries(const std::string& path);

// One registered temporary: removed on destruction (and on SIGINT/SIGTERM) unless released.
class TemporaryFile {
public:
    // Registers a new temporary name beside `target` (temporaryPathFor); creates no file.
    explicit TemporaryFile(const std::string& target);
    ~TemporaryFile();
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    TemporaryFile(TemporaryFile&& other) noexcept;
    TemporaryFile& operator=(TemporaryFile&&) = delete;

    const std::string& path() const { return path_; }
    // The file was renamed into place: keep it, stop watching the name.
    void release();

private:
    std::string path_;
    int slot_ = -1;
};

}  // namespace likeness

#pragma once
// Saving that never truncates an existing file: the bytes go to a temporary file in the same
// folder, are flushed to disk, and the temporary file is renamed over the target.

#include <functional>
#include <iosfwd>
#include <string>

namespace likeness {

// Writes `bytes` to `path` atomically. Throws Error naming the path when any step fails; the
// previous file, if any, is then left untouched.
void writeFileAtomic(const std::string& path, const std::string& bytes);

// Streams into a temporary file through `write`, then renames it over `path` (binary mode).
void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write);

// Reads a whole file. Throws Error naming the path when it cannot be opened or read.
std::string readFile(const std::string& path);

}  // namespace likeness

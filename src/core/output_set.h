#pragma once
// A command's outputs written as one transaction. Every output is declared before any work (an output
// that names an input, two outputs that name one file, or a folder that does not exist is refused
// then), written to a temporary beside its target, and renamed into place by commit() only when every
// one is complete. Destroyed uncommitted (an error, an exception, SIGINT or SIGTERM), the temporaries
// are removed and the previous files stay as they were.

#include <string>
#include <vector>

#include "core/temporary_file.h"

namespace likeness {

class OutputSet {
public:
    // `inputs`: the files the command reads (empty names are skipped).
    explicit OutputSet(std::vector<std::string> inputs = {});

    // Declares `path` an output and returns the temporary to write it to (same folder and extension).
    // Throws Error naming `path` if it is an input, an output already declared, or in a missing folder.
    std::string stage(const std::string& path);

    // Renames every staged file over its target, in the order declared. Throws Error naming the first
    // output that was never written or cannot be renamed.
    void commit();

    // The targets, in the order declared.
    const std::vector<std::string>& targets() const { return targets_; }

private:
    std::vector<std::string> inputs_;
    std::vector<std::string> targets_;
    std::vector<TemporaryFile> staged_;
};

// True when `a` and `b` name the same file: equal after making them absolute and normal, or, when both
// exist, the same file through a link.
bool sameFile(const std::string& a, const std::string& b);

}  // namespace likeness

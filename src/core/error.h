#pragma once
// The one exception type Likeness throws for bad input from the outside world (files, CLI
// arguments, tables without a needed value). Programmer mistakes are assertions instead.

#include <stdexcept>
#include <string>

namespace likeness {

// An error caused by input: the message names the file or field and what was expected.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Throws Error("<file>: <what>") — the form every reader uses.
[[noreturn]] void throwFileError(const std::string& file, const std::string& what);

}  // namespace likeness

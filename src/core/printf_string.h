#pragma once
// printf-style formatting into a std::string (libstdc++ 12 has no std::format): log lines and summaries.

#include <string>

namespace likeness {

// The text std::printf would print for `format` and its arguments.
std::string printfString(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace likeness

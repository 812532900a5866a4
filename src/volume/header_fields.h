#pragma once
// Text helpers shared by the NRRD, MetaImage and INR header parsers (internal to the readers).
// Every parse function throws Error("<file>: <field> ...") on malformed input.

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace likeness::volume::detail {

std::string trim(const std::string& s);
std::string toLower(std::string s);
std::string toUpper(std::string s);
// Splits on whitespace (and, when `commas`, on commas and parentheses too).
std::vector<std::string> splitWords(const std::string& s, bool commas = false);
// Whole-string number parses; `field` names what is parsed in the error.
long long parseInteger(const std::string& word, const std::string& file, const std::string& field);
double parseNumber(const std::string& word, const std::string& file, const std::string& field);
// Exactly `count` numbers from whitespace/comma separated text.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& file,
                                 const std::string& field);
// True/False/1/0 (any case).
bool parseBool(const std::string& word, const std::string& file, const std::string& field);
// The folder of `path` with a trailing '/', or "" for a bare file name.
std::string folderOf(const std::string& path);
// `name` relative to `folder` unless it is absolute.
std::string resolvePath(const std::string& folder, const std::string& name);

// `file` opened for binary reading; throws Error naming it (and the system's reason) when it cannot be.
std::ifstream openForReading(const std::string& file);
// Longest header text a reader parses (16 MiB; a LIST of 100000 slice names fits).
inline constexpr std::size_t kMaxHeaderBytes = std::size_t(1) << 24;
// The first bytes of `file`, at most kMaxHeaderBytes: a header to parse, whatever follows it. Throws
// Error naming the file when it cannot be opened.
std::string readHeaderText(const std::string& file);
// Throws Error naming `file` when `text` (from readHeaderText) was cut at kMaxHeaderBytes.
void checkHeaderComplete(const std::string& text, const std::string& file);

}  // namespace likeness::volume::detail

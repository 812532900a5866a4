#include "volume/header_fields.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace likeness::volume::detail {

std::string trim(const std::string& s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

std::string toLower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string toUpper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return s;
}

std::vector<std::string> splitWords(const std::string& s, bool commas) {
    std::vector<std::string> words;
    std::string word;
    for (char c : s) {
        const bool sep = std::isspace(static_cast<unsigned char>(c)) || (commas && (c == ',' || c == '(' || c == ')'));
        if (sep) {
            if (!word.empty()) words.push_back(word);
            word.clear();
        } else {
            word += c;
        }
    }
    if (!word.empty()) words.push_back(word);
    return words;
}

long long parseInteger(const std::string& word, const std::string& file, const std::string& field) {
    long long value = 0;
    const char* end = word.data() + word.size();
    const auto [ptr, ec] = std::from_chars(word.data(), end, value);
    if (ec != std::errc() || ptr != end || word.empty())
        throwFileError(file, field + ": '" + word + "' is not an integer");
    return value;
}

double parseNumber(const std::string& word, const std::string& file, const std::string& field) {
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (word.empty() || end != word.c_str() + word.size())
        throwFileError(file, field + ": '" + word + "' is not a number");
    return value;
}

std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& file,
                                 const std::string& field) {
    const std::vector<std::string> words = splitWords(text, true);
    if (words.size() != count)
        throwFileError(file, field + ": expected " + std::to_string(count) + " values, found " +
                                 std::to_string(words.size()) + " in '" + text + "'");
    std::vector<double> values;
    for (const std::string& w : words) values.push_back(parseNumber(w, file, field));
    return values;
}

bool parseBool(const std::string& word, const std::string& file, const std::string& field) {
    const std::string w = toLower(trim(word));
    if (w == "true" || w == "1") return true;
    if (w == "false" || w == "0") return false;
    throwFileError(file, field + ": '" + word + "' is not True or False");
}

std::string folderOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string resolvePath(const std::string& folder, const std::string& name) {
    if (!name.empty() && name[0] == '/') return name;
    return folder + name;
}

std::ifstream openForReading(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throwFileError(file, std::string("cannot open for reading: ") + std::strerror(errno));
    return in;
}

std::string readHeaderText(const std::string& file) {
    std::ifstream in = openForReading(file);
    std::string text;
    char chunk[1 << 16];
    while (text.size() < kMaxHeaderBytes && in.read(chunk, sizeof chunk).gcount() > 0)
        text.append(chunk, std::min(static_cast<std::size_t>(in.gcount()), kMaxHeaderBytes - text.size()));
    return text;
}

void checkHeaderComplete(const std::string& text, const std::string& file) {
    if (text.size() >= kMaxHeaderBytes)
        throwFileError(file, "header is longer than " + std::to_string(kMaxHeaderBytes) + " bytes");
}

}  // namespace likeness::volume::detail

#include "mesh/reader_support.h"

#include <charconv>
#include <cmath>
#include <iterator>
#include <sstream>

#include "core/error.h"

namespace likeness::mesh::detail {

std::string readAll(std::istream& in, const std::string& name) {
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throwFileError(name, "read error");
    return bytes;
}

std::string quoted(std::string_view token, std::size_t maxLength) {
    static const char* kHex = "0123456789abcdef";
    std::string out = "'";
    const std::size_t n = std::min(token.size(), maxLength);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    if (token.size() > n) out += "...";
    return out + "'";
}

std::string atLine(std::size_t line) {
    return line > 0 ? " (line " + std::to_string(line) + ")" : std::string();
}

double parseFinite(std::string_view token, const std::string& name, std::size_t line, const char* what) {
    double value = 0.0;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;  // from_chars rejects a leading '+', files use it
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (token.empty() || ec != std::errc() || ptr != last)
        throwFileError(name, std::string("expected ") + what + ", found " + quoted(token) + atLine(line));
    if (!std::isfinite(value))
        throwFileError(name, std::string(what) + " is not finite: " + quoted(token) + atLine(line));
    return value;
}

long long parseInteger(std::string_view token, const std::string& name, std::size_t line, const char* what) {
    long long value = 0;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (token.empty() || ec != std::errc() || ptr != last)
        throwFileError(name, std::string("expected ") + what + " (an integer), found " + quoted(token) + atLine(line));
    return value;
}

void splitTokens(std::string_view line, std::vector<std::string_view>& tokens) {
    tokens.clear();
    std::size_t i = 0;
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; };
    while (i < line.size()) {
        while (i < line.size() && space(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !space(line[i])) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
}

void requireFinite(const Vec3& p, const std::string& name, const std::string& where) {
    if (!p.allFinite()) throwFileError(name, "coordinate is not finite" + where);
}

void finishRead(const TriangleMesh& mesh, const std::string& name) {
    if (mesh.faces.empty()) throwFileError(name, "contains no triangles");
    mesh.validate(name);
}

}  // namespace likeness::mesh::detail

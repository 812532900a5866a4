#pragma once
// Internals shared by the mesh readers: whole-stream reading, strict number parsing and the final
// checks every reader runs. Not part of the public API.

#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh::detail {

// Reads the rest of `in` into a string; throws Error naming `name` on a stream failure.
std::string readAll(std::istream& in, const std::string& name);

// `token` quoted for a message: at most `maxLength` characters, bytes outside printable ASCII as \xNN.
std::string quoted(std::string_view token, std::size_t maxLength = 32);

// " (line N)" for line > 0, "" otherwise: the suffix every text reader appends to its messages.
std::string atLine(std::size_t line);

// Parses a whole token as a finite double; throws Error "<name>: expected <what> ... (line N)".
double parseFinite(std::string_view token, const std::string& name, std::size_t line, const char* what);

// Parses a whole token as a signed integer; throws Error like parseFinite.
long long parseInteger(std::string_view token, const std::string& name, std::size_t line, const char* what);

// Splits `line` at spaces, tabs and \r into `tokens` (views into `line`).
void splitTokens(std::string_view line, std::vector<std::string_view>& tokens);

// Throws unless `p` is finite; `where` is appended to the message (e.g. " (line 7)").
void requireFinite(const Vec3& p, const std::string& name, const std::string& where);

// The checks every reader ends with: at least one triangle, then TriangleMesh::validate.
void finishRead(const TriangleMesh& mesh, const std::string& name);

}  // namespace likeness::mesh::detail

#pragma once
// JSON helpers: reading a file with errors that name it, atomic saving, and checked field access
// whose errors name the field.

#include <string>

#include <nlohmann/json.hpp>

#include "core/types.h"

namespace likeness {

using Json = nlohmann::json;

// Parses a JSON file. Throws Error("<path>: <parse error with byte offset>").
Json readJsonFile(const std::string& path);

// Saves `value` (indented by `indent`, -1 for compact) atomically.
void writeJsonFile(const std::string& path, const Json& value, int indent = 1);

// Checks that `doc["format"]` equals `expected`; `context` (usually the file name) prefixes errors.
void requireFormat(const Json& doc, const std::string& expected, const std::string& context);

// Returns doc[key], throwing Error("<context>: missing field 'key'") when absent.
const Json& requireField(const Json& doc, const std::string& key, const std::string& context);

// Reads a finite number; Error("<context>: expected a number" or "...: not a finite number") otherwise.
double finiteNumber(const Json& value, const std::string& context);

// Reads a 3-vector written as [x, y, z]; errors name `context`.
Vec3 vec3FromJson(const Json& value, const std::string& context);
Json vec3ToJson(const Vec3& v);

}  // namespace likeness

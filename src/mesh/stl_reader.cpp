#include "mesh/stl_reader.h"

#include <cstdint>
#include <cstring>
#include <istream>

#include "core/error.h"
#include "core/text_lines.h"
#include "mesh/polygon_list.h"
#include "mesh/reader_support.h"
#include "mesh/weld_vertices.h"

namespace likeness::mesh {
namespace {

using detail::atLine;
using detail::quoted;

float littleFloat(const char* p) {
    std::uint32_t bits = 0;
    for (int k = 3; k >= 0; --k) bits = bits << 8 | static_cast<unsigned char>(p[k]);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

void readBinary(const std::string& bytes, std::size_t count, const std::string& name, TriangleMesh& mesh) {
    mesh.positions.reserve(3 * count);
    mesh.faces.reserve(count);
    for (std::size_t t = 0; t < count; ++t) {
        const std::size_t offset = 84 + 50 * t;
        for (int c = 0; c < 3; ++c) {
            const char* p = bytes.data() + offset + 12 + 12 * c;
            const Vec3 v(littleFloat(p), littleFloat(p + 4), littleFloat(p + 8));
            detail::requireFinite(
                v, name, " (triangle " + std::to_string(t) + ", byte " + std::to_string(offset + 12 + 12 * c) + ")");
            mesh.positions.push_back(v);
        }
        const int i = static_cast<int>(3 * t);
        mesh.faces.emplace_back(i, i + 1, i + 2);
    }
}

void readAscii(const std::string& text, const std::string& name, TriangleMesh& mesh) {
    std::vector<std::string_view> tokens;
    std::vector<int> corners;
    detail::PolygonList polygons("line");
    bool inLoop = false, sawSolid = false;
    TextLines lines(text);
    std::string_view row;
    while (lines.next(row)) {
        const std::size_t line = lines.lineNumber();
        detail::splitTokens(row, tokens);
        if (tokens.empty()) continue;
        const std::string_view key = tokens[0];
        if (key == "solid") {
            sawSolid = true;
        } else if (!sawSolid) {
            throwFileError(name, "expected 'solid' at the start of an ASCII STL, found " + quoted(key) + atLine(line));
        } else if (key == "outer") {
            if (inLoop) throwFileError(name, "'outer loop' inside a loop" + atLine(line));
            inLoop = true;
            corners.clear();
        } else if (key == "vertex") {
            if (!inLoop) throwFileError(name, "'vertex' outside 'outer loop'" + atLine(line));
            if (tokens.size() < 4) throwFileError(name, "'vertex' needs three coordinates" + atLine(line));
            Vec3 p;
            for (int k = 0; k < 3; ++k) p[k] = detail::parseFinite(tokens[1 + k], name, line, "a coordinate");
            corners.push_back(static_cast<int>(mesh.positions.size()));
            mesh.positions.push_back(p);
        } else if (key == "endloop") {
            if (!inLoop) throwFileError(name, "'endloop' without 'outer loop'" + atLine(line));
            if (corners.size() < 3) throwFileError(name, "facet with fewer than three vertices" + atLine(line));
            detail::requirePolygonCorners(corners.size(), name, atLine(line));
            polygons.add(corners, line);
            inLoop = false;
        } else if (key == "facet" || key == "endfacet" || key == "endsolid") {
            if (inLoop) throwFileError(name, "'" + std::string(key) + "' inside an unfinished loop" + atLine(line));
        } else {
            throwFileError(name, "unexpected " + quoted(key) + " in ASCII STL" + atLine(line));
        }
    }
    if (inLoop) throwFileError(name, "file ends inside a facet (truncated?)" + atLine(lines.lineNumber()));
    polygons.triangulate(mesh, name);
}

}  // namespace

TriangleMesh readStl(std::istream& in, const std::string& name) {
    const std::string bytes = detail::readAll(in, name);
    if (bytes.empty()) throwFileError(name, "empty file");
    TriangleMesh mesh;
    std::uint32_t count = 0;
    if (bytes.size() >= 84)
        for (int k = 3; k >= 0; --k) count = count << 8 | static_cast<unsigned char>(bytes[80 + k]);
    const bool binary = bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count);
    std::size_t start = bytes.find_first_not_of(" \t\r\n");
    const bool ascii =
        start != std::string::npos && bytes.compare(start, 5, "solid") == 0 && bytes.find('\0') == std::string::npos;
    if (binary)
        readBinary(bytes, count, name, mesh);
    else if (ascii)
        readAscii(bytes, name, mesh);
    else if (bytes.size() >= 84)
        throwFileError(name, "binary STL of " + std::to_string(bytes.size()) +
                                 " bytes does not match its triangle count " + std::to_string(count) + " (expected " +
                                 std::to_string(84 + 50 * static_cast<std::uint64_t>(count)) + " bytes)");
    else
        throwFileError(name, "neither ASCII STL (no 'solid') nor binary STL (" + std::to_string(bytes.size()) +
                                 " bytes, shorter than the 84-byte header)");
    weldVertices(mesh, 0.0);
    detail::finishRead(mesh, name);
    return mesh;
}

}  // namespace likeness::mesh

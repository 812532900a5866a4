#include "mesh/obj_reader.h"

#include <istream>

#include "core/error.h"
#include "core/text_lines.h"
#include "mesh/polygon_list.h"
#include "mesh/reader_support.h"

namespace likeness::mesh {
namespace {

using detail::atLine;
using detail::quoted;

bool isKeyword(std::string_view token) {
    for (char c : token)
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
    return true;
}

// Resolves a 1-based or negative OBJ index against `count` defined elements; -1 when absent.
int resolveIndex(std::string_view token, std::size_t count, const std::string& name, std::size_t line,
                 const char* what) {
    const long long i = detail::parseInteger(token, name, line, what);
    const long long n = static_cast<long long>(count);
    const long long resolved = i > 0 ? i - 1 : n + i;
    if (i == 0 || resolved < 0 || resolved >= n)
        throwFileError(name, std::string(what) + " " + std::to_string(i) + " out of range (" + std::to_string(n) +
                                 " defined so far)" + atLine(line));
    return static_cast<int>(resolved);
}

}  // namespace

TriangleMesh readObj(std::istream& in, const std::string& name) {
    const std::string text = detail::readAll(in, name);
    TriangleMesh mesh;
    std::vector<Vec3> fileNormals;
    std::vector<int> normalOf;  // per vertex: index into fileNormals, or -1
    bool everyCornerHasNormal = true;
    std::vector<std::string_view> tokens;
    std::vector<int> corners;
    detail::PolygonList polygons("line");
    TextLines lines(text);
    std::string_view row;
    while (lines.next(row)) {
        const std::size_t line = lines.lineNumber();
        detail::splitTokens(row, tokens);
        for (std::size_t t = 0; t < tokens.size(); ++t)  // a '#' token starts a trailing comment
            if (tokens[t][0] == '#') {
                tokens.resize(t);
                break;
            }
        if (tokens.empty()) continue;
        const std::string_view key = tokens[0];
        if (key == "v" || key == "vn") {
            if (tokens.size() < 4)
                throwFileError(name, "'" + std::string(key) + "' needs three coordinates" + atLine(line));
            Vec3 p;
            for (int k = 0; k < 3; ++k) p[k] = detail::parseFinite(tokens[1 + k], name, line, "a coordinate");
            if (key == "v") {
                mesh.positions.push_back(p);
                normalOf.push_back(-1);
            } else {
                fileNormals.push_back(p);
            }
        } else if (key == "f") {
            if (tokens.size() < 4) throwFileError(name, "face with fewer than three corners" + atLine(line));
            detail::requirePolygonCorners(tokens.size() - 1, name, atLine(line));
            corners.clear();
            for (std::size_t c = 1; c < tokens.size(); ++c) {
                const std::string_view corner = tokens[c];
                const std::size_t slash = corner.find('/');
                const int v = resolveIndex(corner.substr(0, slash), mesh.positions.size(), name, line, "vertex index");
                int n = -1;
                if (slash != std::string_view::npos) {
                    const std::size_t slash2 = corner.find('/', slash + 1);
                    if (slash2 != std::string_view::npos && slash2 + 1 < corner.size())
                        n = resolveIndex(corner.substr(slash2 + 1), fileNormals.size(), name, line, "normal index");
                }
                if (n < 0)
                    everyCornerHasNormal = false;
                else if (normalOf[v] < 0)
                    normalOf[v] = n;
                corners.push_back(v);
            }
            polygons.add(corners, line);
        } else if (!isKeyword(key)) {
            throwFileError(name, "unexpected bytes " + quoted(key) + " (not a text OBJ file?)" + atLine(line));
        }
        // vt, vp, g, o, s, l, p, usemtl, mtllib and other statements do not shape the surface.
    }
    polygons.triangulate(mesh, name);
    if (!fileNormals.empty() && everyCornerHasNormal && !mesh.faces.empty()) {
        mesh.normals.assign(mesh.positions.size(), Vec3::Zero());
        for (std::size_t v = 0; v < normalOf.size(); ++v)
            if (normalOf[v] >= 0) mesh.normals[v] = fileNormals[normalOf[v]].normalized();
    }
    detail::finishRead(mesh, name);
    return mesh;
}

}  // namespace likeness::mesh

#include "mesh/off_reader.h"

#include <istream>
#include <limits>

#include "core/error.h"
#include "mesh/polygon_list.h"
#include "mesh/reader_support.h"

namespace likeness::mesh {
namespace {

using detail::atLine;
using detail::quoted;

// Yields the non-empty, comment-stripped lines of a text as token lists with their line numbers.
class LineSource {
  public:
    explicit LineSource(const std::string& text) : text_(text) {}

    // False at the end of the text; otherwise fills `tokens` (never empty) and `line`.
    bool next(std::vector<std::string_view>& tokens, std::size_t& line) {
        while (pos_ < text_.size()) {
            std::size_t end = text_.find('\n', pos_);
            if (end == std::string::npos) end = text_.size();
            std::string_view row(text_.data() + pos_, end - pos_);
            pos_ = end + 1;
            ++line_;
            if (const std::size_t hash = row.find('#'); hash != std::string_view::npos) row = row.substr(0, hash);
            detail::splitTokens(row, tokens);
            if (!tokens.empty()) {
                line = line_;
                return true;
            }
        }
        line = line_;
        return false;
    }

  private:
    const std::string& text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 0;
};

}  // namespace

TriangleMesh readOff(std::istream& in, const std::string& name) {
    const std::string text = detail::readAll(in, name);
    if (text.empty()) throwFileError(name, "empty file");
    LineSource source(text);
    std::vector<std::string_view> tokens;
    std::size_t line = 0;
    if (!source.next(tokens, line)) throwFileError(name, "no OFF header");
    const std::string_view magic = tokens[0];
    if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF" ||
        magic.find_first_not_of("CNSTOFF") != std::string_view::npos)
        throwFileError(name, "expected an 'OFF' header, found " + quoted(magic) + atLine(line));
    const bool withNormals = magic.find('N') != std::string_view::npos;
    std::size_t first = 1;  // counts may follow the keyword on the same line
    if (tokens.size() > 1 && tokens[1] == "BINARY") throwFileError(name, "binary OFF is not supported" + atLine(line));
    if (tokens.size() == 1) {
        if (!source.next(tokens, line)) throwFileError(name, "file ends before the vertex and face counts");
        first = 0;
    }
    if (tokens.size() < first + 2) throwFileError(name, "expected vertex and face counts" + atLine(line));
    const long long nv = detail::parseInteger(tokens[first], name, line, "a vertex count");
    const long long nf = detail::parseInteger(tokens[first + 1], name, line, "a face count");
    if (nv < 0 || nf < 0 || nv > std::numeric_limits<int>::max())
        throwFileError(name, "invalid counts " + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces" +
                                 atLine(line));
    TriangleMesh mesh;
    const auto cap = static_cast<long long>(text.size() / 2);  // a vertex or face line takes at least 2 bytes
    mesh.positions.reserve(static_cast<std::size_t>(std::min(nv, cap)));
    if (withNormals) mesh.normals.reserve(static_cast<std::size_t>(std::min(nv, cap)));
    for (long long i = 0; i < nv; ++i) {
        if (!source.next(tokens, line))
            throwFileError(name, "file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                                     " vertices (truncated?)" + atLine(line));
        if (tokens.size() < (withNormals ? 6u : 3u))
            throwFileError(name, "vertex line has too few numbers" + atLine(line));
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = detail::parseFinite(tokens[k], name, line, "a coordinate");
        mesh.positions.push_back(p);
        if (withNormals) {
            Vec3 n;
            for (int k = 0; k < 3; ++k) n[k] = detail::parseFinite(tokens[3 + k], name, line, "a normal component");
            mesh.normals.push_back(n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero());
        }
    }
    std::vector<int> corners;
    detail::PolygonList polygons("line");
    for (long long i = 0; i < nf; ++i) {
        if (!source.next(tokens, line))
            throwFileError(name, "file ends after " + std::to_string(i) + " of " + std::to_string(nf) +
                                     " faces (truncated?)" + atLine(line));
        const long long n = detail::parseInteger(tokens[0], name, line, "a face corner count");
        if (n < 3)
            throwFileError(name, "face with " + std::to_string(n) + " corners (at least 3 needed)" + atLine(line));
        detail::requirePolygonCorners(static_cast<std::size_t>(n), name, atLine(line));
        if (static_cast<long long>(tokens.size()) < n + 1)
            throwFileError(name, "face lists fewer indices than its count " + std::to_string(n) + atLine(line));
        corners.clear();
        for (long long k = 1; k <= n; ++k) {
            const long long v = detail::parseInteger(tokens[k], name, line, "a vertex index");
            if (v < 0 || v >= nv)
                throwFileError(name, "vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) +
                                         " vertices)" + atLine(line));
            corners.push_back(static_cast<int>(v));
        }
        polygons.add(corners, line);
    }
    polygons.triangulate(mesh, name);
    detail::finishRead(mesh, name);
    return mesh;
}

}  // namespace likeness::mesh

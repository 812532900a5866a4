#include "mesh/ply_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <limits>

#include "core/error.h"
#include "core/log.h"
#include "mesh/polygon_list.h"
#include "mesh/reader_support.h"

namespace likeness::mesh {
namespace {

using detail::atLine;
using detail::quoted;

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Property {
    std::string name;
    Type type = Type::Float32;
    bool list = false;
    Type countType = Type::UInt8;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

bool parseType(std::string_view s, Type& t) {
    static const std::pair<const char*, Type> kNames[] = {
        {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},    {"uint8", Type::UInt8},
        {"short", Type::Int16},   {"int16", Type::Int16},     {"ushort", Type::UInt16},  {"uint16", Type::UInt16},
        {"int", Type::Int32},     {"int32", Type::Int32},     {"uint", Type::UInt32},    {"uint32", Type::UInt32},
        {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
    for (const auto& [n, type] : kNames)
        if (s == n) {
            t = type;
            return true;
        }
    return false;
}

std::size_t sizeOf(Type t) {
    switch (t) {
        case Type::Int8:
        case Type::UInt8:
            return 1;
        case Type::Int16:
        case Type::UInt16:
            return 2;
        case Type::Int32:
        case Type::UInt32:
        case Type::Float32:
            return 4;
        case Type::Float64:
            return 8;
    }
    return 1;
}

bool isInteger(Type t) {
    return t != Type::Float32 && t != Type::Float64;
}

// Reads scalars from the body in the file's encoding, with positions for error messages.
class Cursor {
  public:
    Cursor(const std::string& bytes, std::size_t pos, std::size_t line, Format format, const std::string& name)
        : bytes_(bytes), pos_(pos), line_(line), format_(format), name_(name) {}

    double value(Type t, const char* what) {
        if (format_ == Format::Ascii) {
            const std::string_view token = nextToken(what);
            if (isInteger(t)) return static_cast<double>(detail::parseInteger(token, name_, line_, what));
            double v = 0.0;
            // Non-finite values are rejected by the caller where they matter.
            if (token == "nan" || token == "-nan" || token == "inf" || token == "-inf")
                v = std::numeric_limits<double>::quiet_NaN();
            else
                v = detail::parseFinite(token, name_, line_, what);
            return v;
        }
        const std::size_t n = sizeOf(t);
        if (bytes_.size() - pos_ < n)
            throwFileError(name_, std::string("file ends early while reading ") + what + " (truncated?) (byte " +
                                      std::to_string(pos_) + ")");
        unsigned char b[8];
        std::memcpy(b, bytes_.data() + pos_, n);
        pos_ += n;
        if (format_ == Format::BinaryBig)
            for (std::size_t k = 0; k < n / 2; ++k) std::swap(b[k], b[n - 1 - k]);
        switch (t) {
            case Type::Int8:
                return static_cast<std::int8_t>(b[0]);
            case Type::UInt8:
                return b[0];
            case Type::Int16:
                return load<std::int16_t>(b);
            case Type::UInt16:
                return load<std::uint16_t>(b);
            case Type::Int32:
                return load<std::int32_t>(b);
            case Type::UInt32:
                return load<std::uint32_t>(b);
            case Type::Float32:
                return load<float>(b);
            case Type::Float64:
                return load<double>(b);
        }
        return 0.0;
    }

    // "line N" (ASCII) or "byte N" (binary): where the value just read ends.
    std::string position() const {
        return format_ == Format::Ascii ? "line " + std::to_string(line_) : "byte " + std::to_string(pos_);
    }
    // The same, as a message suffix " (line N)" / " (byte N)".
    std::string where() const { return " (" + position() + ")"; }
    std::size_t remaining() const { return bytes_.size() - pos_; }

  private:
    template <typename T>
    static double load(const unsigned char* b) {
        T v;
        std::memcpy(&v, b, sizeof v);
        return static_cast<double>(v);
    }

    std::string_view nextToken(const char* what) {
        while (pos_ < bytes_.size()) {
            const char c = bytes_[pos_];
            if (c == '\n')
                ++line_;
            else if (c != ' ' && c != '\t' && c != '\r')
                break;
            ++pos_;
        }
        if (pos_ >= bytes_.size())
            throwFileError(name_,
                           std::string("file ends early while reading ") + what + " (truncated?)" + atLine(line_));
        const std::size_t start = pos_;
        while (pos_ < bytes_.size() && bytes_[pos_] != ' ' && bytes_[pos_] != '\t' && bytes_[pos_] != '\r' &&
               bytes_[pos_] != '\n')
            ++pos_;
        return std::string_view(bytes_).substr(start, pos_ - start);
    }

    const std::string& bytes_;
    std::size_t pos_;
    std::size_t line_;
    Format format_;
    const std::string& name_;
};

struct Header {
    Format format = Format::Ascii;
    std::vector<Element> elements;
    std::size_t bodyStart = 0;                       // byte offset after "end_header\n"
    std::size_t bodyLine = 0;                        // line number of the first body line (ASCII)
    std::size_t skippedLines = 0, firstSkipped = 0;  // unknown lines before the first element
};

// Printable ASCII (and tabs, a trailing \r) only: a header line, not binary junk.
bool isText(std::string_view row) {
    for (char c : row)
        if (!((c >= 0x20 && c < 0x7f) || c == '\t' || c == '\r')) return false;
    return true;
}

Header parseHeader(const std::string& bytes, const std::string& name) {
    Header h;
    bool sawFormat = false;
    std::vector<std::string_view> tokens;
    std::size_t line = 0;
    for (std::size_t pos = 0;;) {
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string::npos)
            throwFileError(name, "header has no 'end_header' line (truncated or not PLY?)" + atLine(line + 1));
        const std::string_view row(bytes.data() + pos, end - pos);
        pos = end + 1;
        ++line;
        detail::splitTokens(row, tokens);
        if (line == 1) {
            if (tokens.size() != 1 || tokens[0] != "ply") throwFileError(name, "does not start with 'ply' (line 1)");
            continue;
        }
        if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") continue;
        const std::string_view key = tokens[0];
        if (key == "format") {
            if (tokens.size() != 3) throwFileError(name, "malformed 'format' line" + atLine(line));
            if (tokens[1] == "ascii")
                h.format = Format::Ascii;
            else if (tokens[1] == "binary_little_endian")
                h.format = Format::BinaryLittle;
            else if (tokens[1] == "binary_big_endian")
                h.format = Format::BinaryBig;
            else
                throwFileError(name, "unknown PLY format " + quoted(tokens[1]) + atLine(line));
            if (tokens[2] != "1.0") throwFileError(name, "unsupported PLY version " + quoted(tokens[2]) + atLine(line));
            sawFormat = true;
        } else if (key == "element") {
            if (tokens.size() != 3) throwFileError(name, "malformed 'element' line" + atLine(line));
            const long long count = detail::parseInteger(tokens[2], name, line, "an element count");
            if (count < 0) throwFileError(name, "negative element count" + atLine(line));
            h.elements.push_back({std::string(tokens[1]), static_cast<std::uint64_t>(count), {}});
        } else if (key == "property") {
            if (h.elements.empty()) throwFileError(name, "'property' before any 'element'" + atLine(line));
            Property p;
            bool ok = false;
            if (tokens.size() == 5 && tokens[1] == "list") {
                p.list = true;
                ok = parseType(tokens[2], p.countType) && parseType(tokens[3], p.type) && isInteger(p.countType);
                p.name = std::string(tokens[4]);
            } else if (tokens.size() == 3) {
                ok = parseType(tokens[1], p.type);
                p.name = std::string(tokens[2]);
            }
            if (!ok) throwFileError(name, "malformed 'property' line or unknown type" + atLine(line));
            h.elements.back().properties.push_back(std::move(p));
        } else if (key == "end_header") {
            if (!sawFormat) throwFileError(name, "header has no 'format' line" + atLine(line));
            h.bodyStart = pos;
            h.bodyLine = line + 1;
            return h;
        } else if (h.elements.empty() && isText(row)) {
            // A note without 'comment' (Blender 2.4x writes "Created by Blender3D ..."): read past it, as
            // Turk's ply.c does. After an element it could be a misspelt 'property' that shifts the data.
            if (h.skippedLines++ == 0) h.firstSkipped = line;
        } else {
            throwFileError(name, "unexpected header line starting with " + quoted(key) + atLine(line));
        }
    }
}

int indexOf(const Element& e, std::initializer_list<const char*> names) {
    for (std::size_t i = 0; i < e.properties.size(); ++i)
        for (const char* n : names)
            if (e.properties[i].name == n && !e.properties[i].list) return static_cast<int>(i);
    return -1;
}

}  // namespace

TriangleMesh readPly(std::istream& in, const std::string& name) {
    const std::string bytes = detail::readAll(in, name);
    if (bytes.empty()) throwFileError(name, "empty file");
    const Header h = parseHeader(bytes, name);
    if (h.skippedLines > 0)
        logWarning(name + ": skipped " + std::to_string(h.skippedLines) +
                   " header line(s) without a PLY keyword (the first at line " + std::to_string(h.firstSkipped) + ")");
    Cursor cursor(bytes, h.bodyStart, h.bodyLine, h.format, name);
    TriangleMesh mesh;
    bool sawVertex = false;
    std::vector<double> values;
    std::vector<int> corners;
    detail::PolygonList polygons("face");
    for (const Element& e : h.elements) {
        if (e.properties.empty()) continue;          // nothing to read, whatever the count says
        const std::size_t cap = cursor.remaining();  // every instance takes at least one byte
        if (e.name == "vertex" && !sawVertex) {
            sawVertex = true;
            const int ix = indexOf(e, {"x"}), iy = indexOf(e, {"y"}), iz = indexOf(e, {"z"});
            const int inx = indexOf(e, {"nx"}), iny = indexOf(e, {"ny"}), inz = indexOf(e, {"nz"});
            const int ir = indexOf(e, {"red"}), ig = indexOf(e, {"green"}), ib = indexOf(e, {"blue"});
            if (ix < 0 || iy < 0 || iz < 0) throwFileError(name, "vertex element lacks x, y or z");
            if (e.count > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
                throwFileError(name, "vertex count " + std::to_string(e.count) + " is too large");
            const bool normals = inx >= 0 && iny >= 0 && inz >= 0;
            mesh.positions.reserve(std::min<std::uint64_t>(e.count, cap));
            if (normals) mesh.normals.reserve(std::min<std::uint64_t>(e.count, cap));
            const bool colors = ir >= 0 && ig >= 0 && ib >= 0;
            if (colors) mesh.colors.reserve(std::min<std::uint64_t>(e.count, cap));
            values.assign(e.properties.size(), 0.0);
            for (std::uint64_t i = 0; i < e.count; ++i) {
                for (std::size_t k = 0; k < e.properties.size(); ++k) {
                    const Property& p = e.properties[k];
                    if (p.list) {
                        const double n = cursor.value(p.countType, "a list count");
                        if (n < 0) throwFileError(name, "negative list count" + cursor.where());
                        for (double j = 0; j < n; ++j) cursor.value(p.type, "a list entry");
                    } else {
                        values[k] = cursor.value(p.type, "a vertex property");
                    }
                }
                const Vec3 x(values[ix], values[iy], values[iz]);
                detail::requireFinite(x, name, " (vertex " + std::to_string(i) + ", " + cursor.position() + ")");
                mesh.positions.push_back(x);
                if (normals) {
                    const Vec3 n(values[inx], values[iny], values[inz]);
                    mesh.normals.push_back(n.allFinite() ? n : Vec3::Zero());
                }
                if (colors) {
                    // Integer channels are 0-255; float channels (some writers) are 0-1.
                    Rgb8 c{};
                    const int channels[3] = {ir, ig, ib};
                    for (int k = 0; k < 3; ++k) {
                        const Property& p = e.properties[channels[k]];
                        const double v = isInteger(p.type) ? values[channels[k]] : 255.0 * values[channels[k]];
                        c[k] = static_cast<std::uint8_t>(std::isfinite(v) ? std::clamp(std::lround(v), 0L, 255L) : 0L);
                    }
                    mesh.colors.push_back(c);
                }
            }
        } else if (e.name == "face") {
            int list = -1;
            for (std::size_t k = 0; k < e.properties.size(); ++k)
                if (e.properties[k].list &&
                    (e.properties[k].name == "vertex_indices" || e.properties[k].name == "vertex_index"))
                    list = static_cast<int>(k);
            if (list < 0) throwFileError(name, "face element has no list property 'vertex_indices'");
            if (!isInteger(e.properties[list].type)) throwFileError(name, "face indices are not of an integer type");
            for (std::uint64_t i = 0; i < e.count; ++i) {
                for (std::size_t k = 0; k < e.properties.size(); ++k) {
                    const Property& p = e.properties[k];
                    if (!p.list) {
                        cursor.value(p.type, "a face property");
                        continue;
                    }
                    const double n = cursor.value(p.countType, "a list count");
                    if (n < 0) throwFileError(name, "negative list count" + cursor.where());
                    if (static_cast<int>(k) != list) {
                        for (double j = 0; j < n; ++j) cursor.value(p.type, "a list entry");
                        continue;
                    }
                    if (n < 3)
                        throwFileError(name, "face " + std::to_string(i) + " has " +
                                                 std::to_string(static_cast<long long>(n)) +
                                                 " vertices (at least 3 needed)" + cursor.where());
                    detail::requirePolygonCorners(static_cast<std::size_t>(n), name, cursor.where());
                    corners.clear();
                    for (double j = 0; j < n; ++j) {
                        const double v = cursor.value(p.type, "a vertex index");
                        if (v < 0 || v > std::numeric_limits<int>::max())
                            throwFileError(name, "face " + std::to_string(i) + " has vertex index " +
                                                     std::to_string(static_cast<long long>(v)) + " out of range" +
                                                     cursor.where());
                        corners.push_back(static_cast<int>(v));
                    }
                    polygons.add(corners, i);
                }
            }
        } else {
            for (std::uint64_t i = 0; i < e.count; ++i)
                for (const Property& p : e.properties) {
                    if (!p.list) {
                        cursor.value(p.type, "a property");
                        continue;
                    }
                    const double n = cursor.value(p.countType, "a list count");
                    if (n < 0) throwFileError(name, "negative list count" + cursor.where());
                    for (double j = 0; j < n; ++j) cursor.value(p.type, "a list entry");
                }
        }
    }
    if (!sawVertex) throwFileError(name, "no vertex element");
    polygons.requireIndicesBelow(mesh.positions.size(), name);
    polygons.triangulate(mesh, name);
    for (Vec3& n : mesh.normals)
        if (n.norm() > 0.0) n.normalize();
    detail::finishRead(mesh, name);
    return mesh;
}

}  // namespace likeness::mesh

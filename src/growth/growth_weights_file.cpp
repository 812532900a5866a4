#include "growth/growth_weights_file.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/base64.h"
#include "core/error.h"
#include "core/json_file.h"

namespace likeness::growth {
namespace {

constexpr const char* kFormat = "likeness-growth-weights/1";

std::string encodeVertices(const std::vector<int>& vertices) {
    std::vector<std::uint8_t> bytes;
    bytes.reserve(vertices.size() * 2);
    std::uint32_t previous = 0;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        std::uint32_t gap = static_cast<std::uint32_t>(vertices[i]) - (i == 0 ? 0u : previous);
        previous = static_cast<std::uint32_t>(vertices[i]);
        do {
            const auto low = static_cast<std::uint8_t>(gap & 0x7f);
            gap >>= 7;
            bytes.push_back(gap ? low | 0x80 : low);
        } while (gap);
    }
    return base64Encode(bytes.data(), bytes.size());
}

std::vector<std::uint8_t> decodeBase64(const Json& value, const std::string& context) {
    if (!value.is_string()) throw Error(context + ": expected a base64 string");
    auto bytes = base64Decode(value.get<std::string>());
    if (!bytes) throw Error(context + ": not valid base64");
    return std::move(*bytes);
}

// The vertex list at `value`: ascending indices below vertexCount.
std::vector<int> decodeVertices(const Json& value, std::size_t vertexCount, const std::string& context) {
    const std::vector<std::uint8_t> bytes = decodeBase64(value, context);
    std::vector<int> vertices;
    std::uint64_t current = 0;
    std::size_t i = 0;
    while (i < bytes.size()) {
        std::uint64_t gap = 0;
        int shift = 0;
        for (;; ++i) {
            if (i >= bytes.size() || shift > 28) throw Error(context + ": truncated or oversized varint");
            gap |= std::uint64_t{bytes[i] & 0x7fu} << shift;
            shift += 7;
            if (!(bytes[i] & 0x80)) break;
        }
        ++i;
        if (!vertices.empty() && gap == 0) throw Error(context + ": vertex indices must be strictly ascending");
        current = vertices.empty() ? gap : current + gap;
        if (current >= vertexCount)
            throw Error(context + ": vertex " + std::to_string(current) + " is outside vertex_count " +
                        std::to_string(vertexCount));
        vertices.push_back(static_cast<int>(current));
    }
    return vertices;
}

Json layerToJson(const SparseWeights& layer) {
    std::vector<int> vertices;
    std::vector<std::uint8_t> bytes;
    layer.forEach([&](int v, float w) {
        vertices.push_back(v);
        std::uint32_t bits;
        std::memcpy(&bits, &w, 4);
        for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
    });
    return {{"count", vertices.size()},
            {"vertices", encodeVertices(vertices)},
            {"weights", base64Encode(bytes.data(), bytes.size())}};
}

SparseWeights layerFromJson(const Json& e, std::size_t vertexCount, const std::string& context) {
    if (!e.is_object()) throw Error(context + ": expected an object {\"count\", \"vertices\", \"weights\"}");
    const Json& count = requireField(e, "count", context);
    if (!count.is_number_unsigned()) throw Error(context + ": 'count' must be a whole number >= 0");
    const std::size_t n = count.get<std::size_t>();
    const std::vector<int> vertices =
        decodeVertices(requireField(e, "vertices", context), vertexCount, context + " vertices");
    if (vertices.size() != n)
        throw Error(context + " vertices: holds " + std::to_string(vertices.size()) + " vertices, 'count' says " +
                    std::to_string(n));
    const std::vector<std::uint8_t> bytes = decodeBase64(requireField(e, "weights", context), context + " weights");
    if (bytes.size() != 4 * n)
        throw Error(context + " weights: " + std::to_string(bytes.size()) +
                    " bytes, expected 4 x count = " + std::to_string(4 * n));
    SparseWeights layer(vertexCount);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t bits = 0;
        for (int k = 0; k < 4; ++k) bits |= std::uint32_t{bytes[4 * i + k]} << (8 * k);
        float w;
        std::memcpy(&w, &bits, 4);
        if (!std::isfinite(w))
            throw Error(context + " weights: weight of vertex " + std::to_string(vertices[i]) + " is not finite");
        layer.set(vertices[i], w);
    }
    return layer;
}

}  // namespace

GrowthWeights readGrowthWeights(const std::string& path) {
    const Json doc = readJsonFile(path);
    requireFormat(doc, kFormat, path);
    const Json& count = requireField(doc, "vertex_count", path);
    if (!count.is_number_unsigned() || count.get<std::size_t>() == 0 || count.get<std::size_t>() > INT32_MAX)
        throw Error(path + ": 'vertex_count' must be a whole number > 0");
    GrowthWeights weights;
    weights.vertexCount = count.get<std::size_t>();
    if (doc.contains("no_growth")) {
        weights.noGrowth.assign(weights.vertexCount, 0);
        for (int v : decodeVertices(doc["no_growth"], weights.vertexCount, path + ": no_growth"))
            weights.noGrowth[static_cast<std::size_t>(v)] = 1;
    }
    const Json& list = requireField(doc, "layers", path);
    if (!list.is_array()) throw Error(path + ": 'layers' must be an array");
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Json& e = list[i];
        std::string where = path + ": layer " + std::to_string(i);
        if (!e.is_object()) throw Error(where + ": expected an object");
        const Json& name = requireField(e, "landmark", where);
        if (!name.is_string() || name.get<std::string>().empty())
            throw Error(where + ": 'landmark' must be a non-empty string");
        where += " ('" + name.get<std::string>() + "')";
        if (weights.find(name.get<std::string>())) throw Error(where + ": duplicate landmark");
        int vertex = -1;
        if (e.contains("vertex")) {
            const Json& v = e["vertex"];
            if (!v.is_number_unsigned() || v.get<std::size_t>() >= weights.vertexCount)
                throw Error(where + ": 'vertex' must be a vertex index below vertex_count");
            vertex = static_cast<int>(v.get<std::size_t>());
        }
        LandmarkWeights& layers = weights.addLayers(name.get<std::string>(), vertex);
        layers.expansion =
            layerFromJson(requireField(e, "expansion", where), weights.vertexCount, where + " expansion");
        layers.shift = layerFromJson(requireField(e, "shift", where), weights.vertexCount, where + " shift");
    }
    return weights;
}

void writeGrowthWeights(const std::string& path, const GrowthWeights& weights, const std::string& mesh) {
    Json doc{{"format", kFormat}, {"vertex_count", weights.vertexCount}};
    if (!mesh.empty()) doc["mesh"] = mesh;
    if (!weights.noGrowth.empty()) {
        std::vector<int> masked;
        for (std::size_t v = 0; v < weights.noGrowth.size(); ++v)
            if (weights.noGrowth[v]) masked.push_back(static_cast<int>(v));
        doc["no_growth"] = encodeVertices(masked);
    }
    Json list = Json::array();
    for (const LandmarkWeights& l : weights.layers) {
        Json e{{"landmark", l.landmark}};
        if (l.vertex >= 0) e["vertex"] = l.vertex;
        e["expansion"] = layerToJson(l.expansion);
        e["shift"] = layerToJson(l.shift);
        list.push_back(std::move(e));
    }
    doc["layers"] = std::move(list);
    writeJsonFile(path, doc);
}

}  // namespace likeness::growth
